#pragma once
// Labelled photo sets for train-detector and detect: a positives folder holds images/ and
// labels/ (YOLO txt, one file per image, same stem; an image without one shows no object), a
// negatives folder holds images only. Images are read with OpenCV and prepared as detection
// sees them; every error names the file.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapping/common/status.h"
#include "mapping/detection/training_samples.h"

namespace richmap::cli {

struct LabelledImage {
  std::string path;
  cv::Size original_size;
  PreparedImage prepared;
  PreparedImage second;  // in a second channel, when asked for (a model with a second look)
  std::vector<cv::Rect2d> boxes;        // the object's, pixels of prepared.pixels
  std::vector<cv::Rect2d> other_boxes;  // the set's other classes
};

// The image files of a folder (jpg, jpeg, png, bmp, tif, tiff; any case), sorted by name.
StatusOr<std::vector<std::string>> ListImages(const std::string& folder);

// A positives folder. label_class: the YOLO class that is the object; boxes of the set's other
// classes (0..class_count-1) are left in the background; a class outside that range is an error
// naming its file and box.
StatusOr<std::vector<LabelledImage>> LoadLabelledFolder(const std::string& folder, int label_class,
                                                        int class_count, int max_side_pixels, CascadeChannel channel,
    std::optional<CascadeChannel> second_channel = std::nullopt);
// The same with the two folders named apart (`detect --images DIR --labels DIR`).
StatusOr<std::vector<LabelledImage>> LoadLabelledImages(const std::string& images_folder,
                                                        const std::string& labels_folder, int label_class,
                                                        int class_count, int max_side_pixels, CascadeChannel channel,
    std::optional<CascadeChannel> second_channel = std::nullopt);
// A negatives folder (boxes empty).
StatusOr<std::vector<LabelledImage>> LoadImageFolder(const std::string& folder, int max_side_pixels, CascadeChannel channel,
    std::optional<CascadeChannel> second_channel = std::nullopt);

}  // namespace richmap::cli
