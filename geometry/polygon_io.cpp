// placeholder: polygon readers land here.
