// richmap detect: a cascade run on a folder of photos, scored against their labels as the
// thesis scored its detectors (image-level rates), with box recall/precision and the curve over
// min_neighbors.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/image_files.h"
#include "cli/commands.h"
#include "cli/detection_data.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "mapping/detection/detection_scoring.h"
#include "mapping/detection/object_detector.h"

namespace richmap::cli {

namespace {

namespace fs = std::filesystem;

struct ImageRun {
  const LabelledImage* image = nullptr;
  bool positive = false;
  std::vector<cv::Rect> candidates;  // prepared-image pixels, as the cascade accepted them
  std::vector<cv::Rect> clusters;    // grouped once; clusters[i] holds neighbours[i] windows
  std::vector<int> neighbours;
  bool overflow = false;             // more candidates than kMaxCandidates: the rest were dropped
  double milliseconds = 0.0;
};

// Grouping is quadratic in the candidates; a weak model on a busy photo can accept hundreds of
// thousands of windows, so the scoring keeps at most this many per image (and says so).
constexpr std::size_t kMaxCandidates = 20000;

// Boxes in the original image's pixels at min_neighbors: clusters of more than that many
// windows (0: every window alone, as OpenCV returns them ungrouped).
std::vector<cv::Rect2d> Grouped(const ImageRun& run, int min_neighbors) {
  std::vector<cv::Rect2d> boxes;
  const double s = 1.0 / run.image->prepared.scale;
  auto add = [&](const cv::Rect& box) { boxes.emplace_back(box.x * s, box.y * s, box.width * s, box.height * s); };
  if (min_neighbors <= 0) {
    for (const cv::Rect& box : run.candidates) add(box);
  } else {
    for (std::size_t i = 0; i < run.clusters.size(); ++i) {
      if (run.neighbours[i] > min_neighbors) add(run.clusters[i]);
    }
  }
  return boxes;
}

std::vector<ScoredImage> ScoredAt(const std::vector<ImageRun>& runs, int min_neighbors) {
  std::vector<ScoredImage> scored;
  for (const ImageRun& run : runs) {
    ScoredImage s;
    s.name = run.image->path;
    s.positive = run.positive;
    const double k = 1.0 / run.image->prepared.scale;
    for (const cv::Rect2d& t : run.image->boxes) s.truth.emplace_back(t.x * k, t.y * k, t.width * k, t.height * k);
    s.detections = Grouped(run, min_neighbors);
    scored.push_back(std::move(s));
  }
  return scored;
}

nlohmann::json ScoresJson(const DetectionScores& s) {
  return {{"positive_images", s.positive_images},
          {"negative_images", s.negative_images},
          {"image_true_positive_rate", s.image_true_positive_rate()},
          {"image_false_positive_rate", s.image_false_positive_rate()},
          {"objects", s.objects},
          {"detections", s.detections},
          {"matched", s.matched},
          {"box_recall", s.box_recall()},
          {"box_precision", s.box_precision()}};
}

// The ROC curve (image TPR against image FPR) as a small PNG.
void PlotCurve(const std::vector<std::pair<double, double>>& fpr_tpr, const std::string& path) {
  constexpr int kSize = 400, kMargin = 50;
  cv::Mat plot(kSize + 2 * kMargin, kSize + 2 * kMargin, CV_8UC3, cv::Scalar(255, 255, 255));
  auto at = [&](double fpr, double tpr) {
    return cv::Point(kMargin + static_cast<int>(fpr * kSize), kMargin + kSize - static_cast<int>(tpr * kSize));
  };
  cv::rectangle(plot, at(0, 1), at(1, 0), cv::Scalar(0, 0, 0), 1);
  for (int k = 1; k < 10; ++k) {
    cv::line(plot, at(k / 10.0, 0), at(k / 10.0, 1), cv::Scalar(230, 230, 230), 1);
    cv::line(plot, at(0, k / 10.0), at(1, k / 10.0), cv::Scalar(230, 230, 230), 1);
  }
  for (std::size_t i = 1; i < fpr_tpr.size(); ++i) {
    cv::line(plot, at(fpr_tpr[i - 1].first, fpr_tpr[i - 1].second), at(fpr_tpr[i].first, fpr_tpr[i].second),
             cv::Scalar(200, 80, 0), 2, cv::LINE_AA);
  }
  for (const auto& [fpr, tpr] : fpr_tpr) cv::circle(plot, at(fpr, tpr), 3, cv::Scalar(200, 80, 0), cv::FILLED);
  cv::putText(plot, "image FPR", cv::Point(kSize / 2, kSize + 2 * kMargin - 12), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0));
  cv::putText(plot, "image TPR", cv::Point(4, kMargin - 16), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  cv::putText(plot, "0", at(0, 0) + cv::Point(-14, 14), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
  cv::putText(plot, "1", at(1, 0) + cv::Point(-4, 16), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
  cv::putText(plot, "1", at(0, 1) + cv::Point(-14, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
  WriteReportImage(path, plot);
}

}  // namespace

int RunDetect(const std::vector<std::string>& args) {
  Flags flags("detect",
              "Runs a cascade on a folder of photos and scores it: image-level rates (a positive image counts\n"
              "when its object is found at IoU >= --min-iou, a negative image is a false positive when anything\n"
              "is found), box recall and precision, the curve over min_neighbors (CSV and PNG) and the time.");
  flags.String("model", "", "cascade XML (OpenCV format)", true);
  flags.String("class", "", "what the model detects: fire_extinguisher or gas_cylinder", true);
  flags.String("images", "", "a folder of images (or a folder with images/ and labels/)", true);
  flags.String("labels", "", "their YOLO labels (default: labels/ beside images/ when there is one)");
  flags.StringList("negatives", "a folder of images without the object (repeat for several)");
  flags.String("out-json", "", "write the report here as well as to stdout");
  flags.String("out-dir", "", "write each image with its detections (red) and labels (green) drawn");
  flags.String("curve", "", "write the curve over min_neighbors to PREFIX.csv and PREFIX.png");
  flags.Int("min-neighbors", 3, "a detection needs more than this many overlapping windows (default: the\n"
            "                            operating point the model names, else 3)");
  flags.Double("scale-factor", 1.1, "ratio between the scales searched");
  flags.Int("min-size", 24, "smallest object searched, pixels of the image as prepared");
  flags.Int("max-side", 1280, "images are shrunk to at most this many pixels on their long side first");
  flags.Double("min-iou", 0.5, "a detection finds an object when their boxes overlap this much");
  flags.Int("label-class", 0, "the YOLO class number of the object in the label files");
  flags.Int("label-classes", 1, "how many classes the label files use (boxes of the others are background)");
  if (auto exit_code = flags.ParseForCommand(args)) return *exit_code;

  auto fail = [](const std::string& message) {
    std::cerr << "detect: " << message << "\n";
    return 1;
  };
  const std::string class_name = flags.GetString("class");
  const ObjectClass object_class = ObjectClassFromString(class_name);
  if (object_class == ObjectClass::kNone) return fail("--class must be fire_extinguisher or gas_cylinder");
  CascadeDetectorOptions detector_options;
  detector_options.scale_factor = flags.GetDouble("scale-factor");
  detector_options.min_neighbors = static_cast<int>(flags.GetInt("min-neighbors"));
  detector_options.min_neighbors_from_model = !flags.WasGiven("min-neighbors");
  detector_options.min_size_pixels = static_cast<int>(flags.GetInt("min-size"));
  const long long max_side = flags.GetInt("max-side");
  const double min_iou = flags.GetDouble("min-iou");
  if (max_side < 64 || max_side > 8192) return fail("--max-side must be 64..8192");
  if (!(min_iou > 0.0 && min_iou <= 1.0)) return fail("--min-iou must be in (0, 1]");

  StatusOr<std::string> xml = ReadTextFile(flags.GetString("model"));
  if (!xml.ok()) return fail(xml.status().message());
  StatusOr<std::unique_ptr<CascadeDetector>> detector = CascadeDetector::FromXml(*xml, object_class, detector_options);
  if (!detector.ok()) return fail(flags.GetString("model") + ": " + detector.status().message());

  std::string images_folder = flags.GetString("images"), labels_folder = flags.GetString("labels");
  std::error_code error;
  if (labels_folder.empty() && fs::is_directory(fs::path(images_folder) / "images", error) &&
      fs::is_directory(fs::path(images_folder) / "labels", error)) {
    labels_folder = (fs::path(images_folder) / "labels").string();
    images_folder = (fs::path(images_folder) / "images").string();
  }
  const int label_class = static_cast<int>(flags.GetInt("label-class"));
  const std::optional<CascadeChannel> second_channel =
      (*detector)->second_look() ? std::optional((*detector)->second_channel()) : std::nullopt;
  StatusOr<std::vector<LabelledImage>> positives =
      labels_folder.empty() ? LoadImageFolder(images_folder, static_cast<int>(max_side), (*detector)->channel(), second_channel)
                            : LoadLabelledImages(images_folder, labels_folder, label_class,
                                                 static_cast<int>(flags.GetInt("label-classes")), static_cast<int>(max_side),
                                                 (*detector)->channel(), second_channel);
  if (!positives.ok()) return fail(positives.status().message());
  std::vector<LabelledImage> negatives;
  for (const std::string& folder : flags.GetStrings("negatives")) {
    StatusOr<std::vector<LabelledImage>> images =
        LoadImageFolder(folder, static_cast<int>(max_side), (*detector)->channel(), second_channel);
    if (!images.ok()) return fail(images.status().message());
    for (auto& image : *images) negatives.push_back(std::move(image));
  }

  std::vector<ImageRun> runs;
  double total_milliseconds = 0.0, total_megapixels = 0.0;
  auto run_on = [&](const LabelledImage& image, bool positive) -> Status {
    const auto started = std::chrono::steady_clock::now();
    StatusOr<std::vector<cv::Rect>> candidates = (*detector)->Candidates(image.prepared.pixels, image.second.pixels);
    if (!candidates.ok()) return Status::Error(image.path + ": " + candidates.status().message());
    ImageRun run;
    run.image = &image;
    run.positive = positive;
    run.candidates = std::move(*candidates);
    if (run.candidates.size() > kMaxCandidates) {
      run.candidates.resize(kMaxCandidates);
      run.overflow = true;
    }
    // The time includes the grouping a live detection does as well.
    run.clusters = GroupCandidates(run.candidates, 1, &run.neighbours);
    run.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    total_milliseconds += run.milliseconds;
    total_megapixels += image.prepared.pixels.total() / 1e6;
    runs.push_back(std::move(run));
    return Status::Ok();
  };
  // A folder with no labels is run and reported, not scored as positives.
  const bool labelled = !labels_folder.empty();
  for (const LabelledImage& image : *positives) {
    if (Status s = run_on(image, labelled); !s.ok()) return fail(s.message());
  }
  for (const LabelledImage& image : negatives) {
    if (Status s = run_on(image, false); !s.ok()) return fail(s.message());
  }

  const int min_neighbors = (*detector)->min_neighbors();
  std::vector<ScoredImage> scored = ScoredAt(runs, min_neighbors);
  const DetectionScores scores = ScoreDetections(scored, min_iou);
  nlohmann::json report = {{"model", flags.GetString("model")},
                           {"class", class_name},
                           {"window", {(*detector)->window().width, (*detector)->window().height}},
                           {"channel", ToString((*detector)->channel())},
                           {"min_neighbors", min_neighbors},
                           {"scale_factor", detector_options.scale_factor},
                           {"min_size_pixels", detector_options.min_size_pixels},
                           {"max_side_pixels", max_side},
                           {"min_iou", min_iou},
                           {"labelled", labelled},
                           {"images", runs.size()},
                           {"milliseconds_per_image", runs.empty() ? 0.0 : total_milliseconds / runs.size()},
                           {"milliseconds_per_megapixel", total_megapixels > 0 ? total_milliseconds / total_megapixels : 0.0}};
  report.update(ScoresJson(scores));
  int overflowing = 0;
  for (const ImageRun& run : runs) overflowing += run.overflow ? 1 : 0;
  report["images_over_candidate_limit"] = overflowing;

  // The curve: every min_neighbors from 0 until nothing is detected any more.
  nlohmann::json curve = nlohmann::json::array();
  std::vector<std::pair<double, double>> roc;
  std::string csv = "min_neighbors,image_tpr,image_fpr,box_recall,box_precision,detections\n";
  for (int k = 0; k <= 100; ++k) {
    const DetectionScores at = ScoreDetections(ScoredAt(runs, k), min_iou);
    curve.push_back({{"min_neighbors", k}, {"image_tpr", at.image_true_positive_rate()},
                     {"image_fpr", at.image_false_positive_rate()}, {"box_recall", at.box_recall()},
                     {"box_precision", at.box_precision()}});
    roc.emplace_back(at.image_false_positive_rate(), at.image_true_positive_rate());
    csv += std::to_string(k) + "," + std::to_string(at.image_true_positive_rate()) + "," +
           std::to_string(at.image_false_positive_rate()) + "," + std::to_string(at.box_recall()) + "," +
           std::to_string(at.box_precision()) + "," + std::to_string(at.detections) + "\n";
    if (at.detections == 0) break;
  }
  report["curve"] = curve;
  nlohmann::json per_image = nlohmann::json::array();
  for (const ScoredImage& s : scored) {
    nlohmann::json boxes = nlohmann::json::array();
    for (const cv::Rect2d& b : s.detections) boxes.push_back({b.x, b.y, b.width, b.height});
    per_image.push_back({{"image", s.name}, {"positive", s.positive}, {"detections", boxes}});
  }
  report["per_image"] = per_image;

  if (!flags.GetString("curve").empty()) {
    std::ofstream(flags.GetString("curve") + ".csv") << csv;
    PlotCurve(roc, flags.GetString("curve") + ".png");
  }
  if (!flags.GetString("out-dir").empty()) {
    const fs::path out_dir(flags.GetString("out-dir"));
    fs::create_directories(out_dir, error);
    if (error) return fail(out_dir.string() + ": cannot create: " + error.message());
    for (const ScoredImage& s : scored) {
      StatusOr<cv::Mat> read = ReadImageFile(s.name, cv::IMREAD_COLOR);
      if (!read.ok() || read->empty()) continue;
      cv::Mat image = std::move(read).value();
      for (const cv::Rect2d& t : s.truth) cv::rectangle(image, cv::Rect(t), cv::Scalar(0, 200, 0), 3);
      for (const cv::Rect2d& d : s.detections) cv::rectangle(image, cv::Rect(d), cv::Scalar(0, 0, 255), 3);
      const fs::path name = out_dir / (std::string(s.positive ? "pos-" : "neg-") + fs::path(s.name).stem().string() + ".jpg");
      WriteReportImage(name.string(), image);
    }
  }
  const std::string text = report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  if (!flags.GetString("out-json").empty()) {
    std::ofstream out(flags.GetString("out-json"));
    out << text << "\n";
    if (!out) return fail(flags.GetString("out-json") + ": cannot write");
  }
  // stdout gets the summary; the per-image list stays in the file.
  report.erase("per_image");
  report.erase("curve");
  std::cout << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return 0;
}

}  // namespace richmap::cli
