// The module ReadImageFile and WriteImageFile load (cli/image_files.h): OpenCV's image codecs
// behind two C entry points. cv::Mat crosses the boundary: both sides link the same opencv_core.

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace {

void CopyMessage(const std::exception& e, char* error, int error_size) {
  if (error_size <= 0) return;
  const std::string message = e.what();
  const std::size_t n = std::min<std::size_t>(message.size(), static_cast<std::size_t>(error_size - 1));
  message.copy(error, n);
  error[n] = '\0';
}

}  // namespace

extern "C" __attribute__((visibility("default"))) bool richmap_read_image(const char* path, int flags, cv::Mat* out,
                                                                           char* error, int error_size) {
  try {
    *out = cv::imread(path, flags);
    return true;
  } catch (const std::exception& e) {
    CopyMessage(e, error, error_size);
    return false;
  }
}

extern "C" __attribute__((visibility("default"))) bool richmap_write_image(const char* path, const cv::Mat* image,
                                                                            char* error, int error_size) {
  try {
    if (cv::imwrite(path, *image)) return true;
    CopyMessage(std::runtime_error("the encoder refused it"), error, error_size);
    return false;
  } catch (const std::exception& e) {
    CopyMessage(e, error, error_size);
    return false;
  }
}
