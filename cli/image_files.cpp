#include "cli/image_files.h"

#include <dlfcn.h>
#include <unistd.h>

#include <iostream>
#include <mutex>
#include <vector>

namespace richmap::cli {
namespace {

using ReadFn = bool (*)(const char*, int, cv::Mat*, char*, int);
using WriteFn = bool (*)(const char*, const cv::Mat*, char*, int);

struct Module {
  ReadFn read = nullptr;
  WriteFn write = nullptr;
  std::string error;  // why it did not load
};

constexpr const char* kModuleName = "librichmap_image_files.so";

// Beside the executable first (the build folder, or wherever it was installed with it), then
// the loader's search path.
const Module& LoadedModule() {
  static Module module;
  static std::once_flag once;
  std::call_once(once, [] {
    std::vector<std::string> candidates;
    std::vector<char> exe(4096);
    const ssize_t n = readlink("/proc/self/exe", exe.data(), exe.size() - 1);
    if (n > 0) {
      std::string dir(exe.data(), static_cast<std::size_t>(n));
      dir = dir.substr(0, dir.rfind('/') + 1);
      candidates.push_back(dir + kModuleName);
    }
    candidates.push_back(kModuleName);
    for (const std::string& candidate : candidates) {
      void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) {
        if (!module.error.empty()) module.error += "; ";
        module.error += dlerror();
        continue;
      }
      module.read = reinterpret_cast<ReadFn>(dlsym(handle, "richmap_read_image"));
      module.write = reinterpret_cast<WriteFn>(dlsym(handle, "richmap_write_image"));
      if (module.read != nullptr && module.write != nullptr) {
        module.error.clear();
        return;
      }
      module.error = candidate + ": lacks richmap_read_image / richmap_write_image";
      module.read = nullptr;
      module.write = nullptr;
    }
    module.error = std::string("cannot load ") + kModuleName + ", which reads and writes image files (it is built beside "
                   "the richmap executable and must stay there): " + module.error;
  });
  return module;
}

}  // namespace

StatusOr<cv::Mat> ReadImageFile(const std::string& path, int imread_flags) {
  const Module& module = LoadedModule();
  if (module.read == nullptr) return Status::Error(path + ": " + module.error);
  cv::Mat image;
  char error[512] = "";
  if (!module.read(path.c_str(), imread_flags, &image, error, sizeof(error))) {
    return Status::Error(path + ": cannot read the image: " + error);
  }
  return image;
}

Status WriteImageFile(const std::string& path, const cv::Mat& image) {
  const Module& module = LoadedModule();
  if (module.write == nullptr) return Status::Error(path + ": " + module.error);
  char error[512] = "";
  if (!module.write(path.c_str(), &image, error, sizeof(error))) return Status::Error("cannot write " + path + ": " + error);
  return Status::Ok();
}

void WriteReportImage(const std::string& path, const cv::Mat& image) {
  if (Status s = WriteImageFile(path, image); !s.ok()) std::cerr << "richmap: " << s.message() << "\n";
}

}  // namespace richmap::cli
