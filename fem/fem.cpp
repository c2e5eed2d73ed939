// quadra_fem: placeholder translation unit until the heat solver lands (issue 4).
namespace quadra::fem {
/// Version tag of the FEM library.
int fem_library_version() { return 0; }
}  // namespace quadra::fem
