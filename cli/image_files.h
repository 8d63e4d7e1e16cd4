#pragma once
// Photo files (detection and calibration images, report pictures): cv::imread and cv::imwrite,
// loaded on first use from the module built beside the executable (librichmap_image_files.so).
// OpenCV's codecs link GDAL and with it some 250 libraries: loaded at start they cost every
// richmap process about 40 MB (29 MB of library pages, 11 MB of heap their initialisers
// allocate), and `serve`, `slam` and `map` read no photo file.

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>  // the cv::IMREAD_* flags only: the functions are not linked

#include "mapping/common/status.h"

namespace richmap::cli {

// As cv::imread(path, imread_flags); an error names the file, or the module that could not load.
StatusOr<cv::Mat> ReadImageFile(const std::string& path, int imread_flags);
// As cv::imwrite (the format from the extension).
Status WriteImageFile(const std::string& path, const cv::Mat& image);
// A picture for a person to look at (a report, a plot): written, or why not said on stderr; the
// command goes on.
void WriteReportImage(const std::string& path, const cv::Mat& image);

}  // namespace richmap::cli
