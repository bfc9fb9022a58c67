#include "step/step_api.h"

#include <dlfcn.h>
#include <unistd.h>

#include <Standard_Version.hxx>  // macros only: nothing of OpenCASCADE is linked for them
#include <filesystem>
#include <mutex>
#include <system_error>

#include "core/errors.h"

namespace spiralcool {

namespace {

constexpr const char* kPlugin = "libspiralcool_step.so";

std::filesystem::path executable_folder() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : self.parent_path();
}

const StepApi* load() {
  void* handle = nullptr;
  const std::filesystem::path beside = executable_folder() / kPlugin;
  std::error_code ec;
  // The plugin built with this executable, beside it; only without one the loader's search path
  // (an installed copy). One that is there but does not load is an error, not a reason to take
  // another copy from elsewhere.
  if (!executable_folder().empty() && std::filesystem::exists(beside, ec)) {
    handle = dlopen(beside.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = dlerror();
      throw Error(beside.string() + ": cannot be loaded: " + (e ? e : "unknown"));
    }
  } else {
    handle = dlopen(kPlugin, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = dlerror();
      throw Error(std::string(kPlugin) + ": cannot be loaded: " + (e ? e : "not found"));
    }
  }
  using Entry = const StepApi* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "spiralcool_step_api_v1"));
  if (!entry) throw Error(std::string(kPlugin) + ": has no spiralcool_step_api_v1");
  return entry();
}

}  // namespace

const StepApi& step_api() {
  static std::once_flag once;
  static const StepApi* api = nullptr;
  std::call_once(once, [] { api = load(); });
  return *api;
}

std::string opencascade_version() {
  return "OpenCASCADE " OCC_VERSION_COMPLETE;
}

}  // namespace spiralcool
