#include "cli/image_files.h"
#include "cli/detection_data.h"

#include <algorithm>
#include <filesystem>
#include <system_error>


#include "cli/file_text.h"

namespace richmap::cli {

namespace fs = std::filesystem;

StatusOr<std::vector<std::string>> ListImages(const std::string& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error)) return Status::Error(folder + ": not a folder");
  std::vector<std::string> paths;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    if (!entry.is_regular_file(error)) continue;
    std::string extension = entry.path().extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    if (extension == ".jpg" || extension == ".jpeg" || extension == ".png" || extension == ".bmp" ||
        extension == ".tif" || extension == ".tiff") {
      paths.push_back(entry.path().string());
    }
  }
  if (error) return Status::Error(folder + ": cannot list: " + error.message());
  if (paths.empty()) return Status::Error(folder + ": holds no images (jpg, png, bmp, tif)");
  std::sort(paths.begin(), paths.end());
  return paths;
}

namespace {

StatusOr<LabelledImage> ReadImage(const std::string& path, int max_side_pixels, CascadeChannel channel,
    std::optional<CascadeChannel> second_channel) {
  StatusOr<cv::Mat> read = ReadImageFile(path, cv::IMREAD_COLOR);
  if (!read.ok()) return read.status();
  cv::Mat image = std::move(read).value();
  if (image.empty()) return Status::Error(path + ": not a readable image (missing, truncated or not an image)");
  LabelledImage labelled;
  labelled.path = path;
  labelled.original_size = image.size();
  labelled.prepared = PrepareForDetection(image, max_side_pixels, channel);
  if (second_channel) labelled.second = PrepareForDetection(image, max_side_pixels, *second_channel);
  return labelled;
}

}  // namespace

StatusOr<std::vector<LabelledImage>> LoadLabelledFolder(const std::string& folder, int label_class,
                                                        int class_count, int max_side_pixels, CascadeChannel channel,
    std::optional<CascadeChannel> second_channel) {
  std::error_code error;
  if (!fs::is_directory(fs::path(folder) / "labels", error) || !fs::is_directory(fs::path(folder) / "images", error)) {
    return Status::Error(folder + ": a positives folder needs images/ and labels/ (YOLO txt)");
  }
  return LoadLabelledImages((fs::path(folder) / "images").string(), (fs::path(folder) / "labels").string(), label_class,
                            class_count, max_side_pixels, channel, second_channel);
}

StatusOr<std::vector<LabelledImage>> LoadLabelledImages(const std::string& images_folder_name,
                                                        const std::string& labels_folder_name, int label_class,
                                                        int class_count, int max_side_pixels, CascadeChannel channel,
    std::optional<CascadeChannel> second_channel) {
  const fs::path labels_folder(labels_folder_name);
  std::error_code error;
  if (!fs::is_directory(labels_folder, error)) return Status::Error(labels_folder_name + ": not a folder");
  StatusOr<std::vector<std::string>> paths = ListImages(images_folder_name);
  if (!paths.ok()) return paths.status();
  std::vector<LabelledImage> images;
  for (const std::string& path : *paths) {
    StatusOr<LabelledImage> image = ReadImage(path, max_side_pixels, channel, second_channel);
    if (!image.ok()) return image.status();
    const fs::path label_path = labels_folder / (fs::path(path).stem().string() + ".txt");
    if (fs::exists(label_path, error)) {
      StatusOr<std::string> text = ReadTextFile(label_path.string());
      if (!text.ok()) return text.status();
      StatusOr<std::vector<YoloBox>> boxes = ParseYoloLabels(*text);
      if (!boxes.ok()) return Status::Error(label_path.string() + ": " + boxes.status().message());
      for (std::size_t k = 0; k < boxes->size(); ++k) {
        const YoloBox& box = (*boxes)[k];
        const std::string where = label_path.string() + ": box " + std::to_string(k + 1) + ": ";
        if (box.class_id >= class_count) {
          return Status::Error(where + "unknown class " + std::to_string(box.class_id) + " (the set has " +
                               std::to_string(class_count) + ", --label-classes)");
        }
        StatusOr<cv::Rect2d> pixels = YoloBoxPixels(box, image->prepared.pixels.cols, image->prepared.pixels.rows);
        if (!pixels.ok()) return Status::Error(where + pixels.status().message());
        (box.class_id == label_class ? image->boxes : image->other_boxes).push_back(*pixels);
      }
    }
    images.push_back(std::move(*image));
  }
  return images;
}

StatusOr<std::vector<LabelledImage>> LoadImageFolder(const std::string& folder, int max_side_pixels, CascadeChannel channel,
    std::optional<CascadeChannel> second_channel) {
  StatusOr<std::vector<std::string>> paths = ListImages(folder);
  if (!paths.ok()) return paths.status();
  std::vector<LabelledImage> images;
  for (const std::string& path : *paths) {
    StatusOr<LabelledImage> image = ReadImage(path, max_side_pixels, channel, second_channel);
    if (!image.ok()) return image.status();
    images.push_back(std::move(*image));
  }
  return images;
}

}  // namespace richmap::cli
