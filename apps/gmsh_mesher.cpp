// Gmsh's quad meshers for `quadra bench`. Built with QUADRA_HAVE_GMSH, Gmsh itself is in a
// module, libquadra_gmsh.so (apps/gmsh/gmsh_plugin.cpp), opened here on first use: quadra does
// not load Gmsh's 91 shared libraries unless a Gmsh run is asked for.
#include "apps/gmsh_mesher.hpp"

#include <stdexcept>

#ifdef QUADRA_HAVE_GMSH
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "apps/gmsh/gmsh_plugin.hpp"
#endif

namespace quadra::apps {

#ifndef QUADRA_HAVE_GMSH

bool gmsh_available() { return false; }
std::string gmsh_version() { return ""; }
mesh::MixedMesh gmsh_mesh(const geometry::Polygon&, double, GmshSetting) {
  throw std::runtime_error("quadra was built without Gmsh (install libgmsh-dev and rebuild)");
}

#else

namespace {

constexpr const char* kModule = "libquadra_gmsh.so";

/// The module's entry points, or the reason it could not be opened.
struct GmshModule {
  QuadraGmshVersionFn version = nullptr;
  QuadraGmshMeshFn mesh = nullptr;
  std::string error;
};

/// Where the module is looked for: $QUADRA_GMSH_MODULE, next to the executable (the build
/// tree), the install's lib/quadra.
std::vector<std::filesystem::path> module_candidates() {
  std::vector<std::filesystem::path> out;
  if (const char* env = std::getenv("QUADRA_GMSH_MODULE")) out.emplace_back(env);
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / kModule);
  out.push_back(std::filesystem::path(QUADRA_GMSH_MODULE_DIR) / kModule);
  return out;
}

/// Opens the module once (it stays loaded: Gmsh finalizes at exit).
const GmshModule& gmsh_module() {
  static const GmshModule module = [] {
    GmshModule m;
    for (const auto& path : module_candidates()) {
      void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) {
        m.error += (m.error.empty() ? "" : "; ") + std::string(dlerror());
        continue;
      }
      m.version = reinterpret_cast<QuadraGmshVersionFn>(dlsym(handle, "quadra_gmsh_version_v2"));
      m.mesh = reinterpret_cast<QuadraGmshMeshFn>(dlsym(handle, "quadra_gmsh_mesh_v2"));
      if (m.version != nullptr && m.mesh != nullptr) return m;
      m.error += (m.error.empty() ? "" : "; ") + path.string() +
                 ": not a quadra Gmsh module of this version (rebuild it with quadra)";
      m.version = nullptr, m.mesh = nullptr;
    }
    return m;
  }();
  return module;
}

}  // namespace

bool gmsh_available() { return gmsh_module().mesh != nullptr; }

std::string gmsh_version() {
  const GmshModule& m = gmsh_module();
  return m.version != nullptr ? m.version() : "";
}

mesh::MixedMesh gmsh_mesh(const geometry::Polygon& polygon, double h, GmshSetting setting) {
  const GmshModule& m = gmsh_module();
  if (m.mesh == nullptr)
    throw std::runtime_error("Gmsh's module " + std::string(kModule) +
                             " could not be loaded: " + m.error);
  mesh::MixedMesh out;
  std::string error;
  const bool alg6 = setting == GmshSetting::alg6_blossom || setting == GmshSetting::alg6_allquad;
  const bool allquad = setting == GmshSetting::allquad || setting == GmshSetting::alg6_allquad;
  if (!m.mesh(&polygon, h, alg6 ? 6 : 8, allquad, &out, &error)) throw std::runtime_error(error);
  return out;
}

#endif

}  // namespace quadra::apps
