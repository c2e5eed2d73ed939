// placeholder: DCEL implementation lands here.
