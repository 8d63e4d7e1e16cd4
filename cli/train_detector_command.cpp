// richmap train-detector: an MB-LBP cascade from labelled photos, written as OpenCV XML.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/detection_data.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "mapping/detection/cascade_trainer.h"
#include "mapping/detection/object_detector.h"
#include "runtime/thread_pool.h"

namespace richmap::cli {

namespace {

StatusOr<cv::Size> ParseWindow(const std::string& text) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X')) {
    return Status::Error("--window must be WIDTHxHEIGHT, got '" + text + "'");
  }
  return cv::Size(width, height);
}

}  // namespace

// A second look stops when the first look's false alarms run out, after five or six stages
// on the shipped sets; this bounds it.
constexpr int kSecondLookMaxStages = 10;

int RunTrainDetector(const std::vector<std::string>& args) {
  Flags flags("train-detector",
              "Trains a cascade of boosted stumps on MB-LBP features (Viola-Jones, as the thesis's detector)\n"
              "from labelled photos and writes it as OpenCV cascade XML (loads in cv::CascadeClassifier).\n"
              "Each positives folder holds images/ and labels/ (YOLO txt); each negatives folder holds images\n"
              "without the object. The positives' images, their boxes masked, also give negatives.");
  flags.String("class", "", "what the model detects: fire_extinguisher or gas_cylinder", true);
  flags.StringList("positives",
                   "a folder with images/ and labels/ (repeat for several); DIR:N gives its boxes N jittered\n"
                   "                            copies instead of --copies (to weigh a small set from the robot's own place)",
                   true);
  flags.StringList("negatives", "a folder of images without the object (repeat for several)");
  flags.StringList("hard-negatives",
                   "a folder with images/ and labels/ whose boxes, of any class, are things not to take for\n"
                   "                            the object (another set's objects); the positives' boxes of other classes are too");
  flags.String("out", "", "the cascade XML to write", true);
  flags.String("window", "20x40", "detection window, WIDTHxHEIGHT pixels (the thesis: 30x64)");
  flags.String("channel", "grey",
               "what the cascade looks at: grey, or redness (how red and saturated each pixel is; for\n"
               "                            red objects, recorded in the XML, which OpenCV still loads)");
  flags.Int("stages", 20, "most stages to train");
  flags.Double("min-hit-rate", 0.995, "each stage keeps at least this share of the positives");
  flags.Double("max-false-alarm", 0.5, "each stage passes at most this share of its negatives");
  flags.Int("max-weak", 100, "most weak classifiers per stage");
  flags.Int("negatives-per-stage", 0,
            "negative windows mined per stage (0: as many as positives; 1000 for a second look)");
  flags.Int("copies", 4, "jittered copies per labelled box, besides the box and its mirror");
  flags.Double("max-rotation", 4.0,
               "jittered copies are turned by up to this many degrees (photos held by hand lean;\n"
               "                            a robot's camera is level)");
  flags.Int("label-class", 0, "the YOLO class number of the object in the label files");
  flags.Int("label-classes", 1, "how many classes the label files use (boxes of the others are background)");
  flags.Int("max-side", 1280, "images are shrunk to at most this many pixels on their long side, as detect does");
  flags.Bool("no-masked-negatives", "do not mine negatives from the positives' images");
  flags.Int("seed", 1, "seed for sample jitter and negative mining (a run repeats exactly)");
  flags.Int("min-neighbors", 0,
            "the operating point to record in the XML, measured on held-out photos: detect, serve and\n"
            "                            map then need more than this many overlapping windows (0: none recorded)");
  flags.String("second-look", "",
               "then train a second look on this channel (grey) for the model just trained, as\n"
               "                            --second-look-of does, and write both into --out: one command for both");
  flags.String("second-look-of", "",
               "train a second look for this model (its XML) instead of a new model: a cascade on --channel\n"
               "                            trained on the windows the model accepts where there is no object, written\n"
               "                            into --out together with the model (OpenCV runs the model alone)");
  flags.Int("threads", 0, "worker threads (0: all cores)");
  if (auto exit_code = flags.ParseForCommand(args)) return *exit_code;

  const std::string class_name = flags.GetString("class");
  if (ObjectClassFromString(class_name) == ObjectClass::kNone) {
    std::cerr << "train-detector: --class must be fire_extinguisher or gas_cylinder, got '" << class_name << "'\n";
    return 2;
  }
  StatusOr<cv::Size> window = ParseWindow(flags.GetString("window"));
  if (!window.ok()) {
    std::cerr << "train-detector: " << window.status().message() << "\n";
    return 2;
  }
  StatusOr<CascadeChannel> channel = CascadeChannelFromString(flags.GetString("channel"));
  if (!channel.ok()) {
    std::cerr << "train-detector: --channel: " << channel.status().message() << "\n";
    return 2;
  }
  // A second look: the first model gates what is trained on, and the images are read in both channels.
  std::optional<LbpCascade> gate;
  if (!flags.GetString("second-look").empty()) {
    if (!flags.GetString("second-look-of").empty()) {
      std::cerr << "train-detector: --second-look trains a model and its second look; --second-look-of only the latter: give one\n";
      return 2;
    }
    if (StatusOr<CascadeChannel> c = CascadeChannelFromString(flags.GetString("second-look")); !c.ok()) {
      std::cerr << "train-detector: --second-look: " << c.status().message() << "\n";
      return 2;
    }
  }
  if (!flags.GetString("second-look-of").empty()) {
    StatusOr<std::string> xml = ReadTextFile(flags.GetString("second-look-of"));
    if (!xml.ok()) {
      std::cerr << "train-detector: --second-look-of: " << xml.status().message() << "\n";
      return 2;
    }
    StatusOr<LbpCascade> first = FromOpenCvXml(*xml);
    if (!first.ok()) {
      std::cerr << "train-detector: " << flags.GetString("second-look-of") << ": " << first.status().message() << "\n";
      return 2;
    }
    if (first->second_look) {
      std::cerr << "train-detector: " << flags.GetString("second-look-of") << " already has a second look\n";
      return 2;
    }
    gate = std::move(*first);
    if (!flags.WasGiven("window")) window = cv::Size(gate->window_width, gate->window_height);
  }
  const std::optional<CascadeChannel> gate_channel = gate ? std::optional(gate->channel) : std::nullopt;
  const long long min_neighbors = flags.GetInt("min-neighbors");
  if (min_neighbors < 0 || min_neighbors > 50) {
    std::cerr << "train-detector: --min-neighbors must be 0..50\n";
    return 2;
  }
  CascadeTrainerOptions options;
  options.window_width = window->width;
  options.window_height = window->height;
  options.stages = static_cast<int>(flags.GetInt("stages"));
  options.min_hit_rate = flags.GetDouble("min-hit-rate");
  options.max_false_alarm = flags.GetDouble("max-false-alarm");
  options.max_weak_per_stage = static_cast<int>(flags.GetInt("max-weak"));
  options.negatives_per_stage = static_cast<int>(flags.GetInt("negatives-per-stage"));
  // A first look lets through about 1 window in 10^5 of the backgrounds: a few thousand in all,
  // too few to match thousands of positives stage after stage.
  constexpr int kSecondLookNegativesPerStage = 1000;
  if (gate && !flags.WasGiven("negatives-per-stage")) options.negatives_per_stage = kSecondLookNegativesPerStage;
  options.seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
  if (Status s = options.Validate(); !s.ok()) {
    std::cerr << "train-detector: " << s.message() << "\n";
    return 2;
  }
  const long long copies = flags.GetInt("copies");
  const long long threads = flags.GetInt("threads");
  const long long max_side = flags.GetInt("max-side");
  const double max_rotation_degrees = flags.GetDouble("max-rotation");
  if (!(max_rotation_degrees >= 0.0 && max_rotation_degrees <= 45.0)) {
    std::cerr << "train-detector: --max-rotation must be 0..45 degrees\n";
    return 2;
  }
  if (copies < 0 || copies > 100 || threads < 0 || threads > 256 || max_side < 64 || max_side > 8192) {
    std::cerr << "train-detector: --copies must be 0..100, --threads 0..256, --max-side 64..8192\n";
    return 2;
  }
  const auto started = std::chrono::steady_clock::now();

  std::vector<LabelledImage> positive_images, negative_images;
  std::vector<int> copies_of_image;  // jittered copies per box, by positive image
  for (std::string folder : flags.GetStrings("positives")) {
    long long folder_copies = copies;
    if (const std::size_t colon = folder.rfind(':');
        colon != std::string::npos && colon + 1 < folder.size() &&
        folder.find_first_not_of("0123456789", colon + 1) == std::string::npos) {
      folder_copies = std::stoll(folder.substr(colon + 1).substr(0, 4));
      folder = folder.substr(0, colon);
      if (folder_copies > 200) {
        std::cerr << "train-detector: --positives DIR:N takes N up to 200\n";
        return 2;
      }
    }
    StatusOr<std::vector<LabelledImage>> images =
        LoadLabelledFolder(folder, static_cast<int>(flags.GetInt("label-class")),
                           static_cast<int>(flags.GetInt("label-classes")), static_cast<int>(max_side), *channel,
                           gate_channel);
    if (!images.ok()) {
      std::cerr << "train-detector: " << images.status().message() << "\n";
      return 1;
    }
    for (auto& image : *images) {
      positive_images.push_back(std::move(image));
      copies_of_image.push_back(static_cast<int>(folder_copies));
    }
  }
  for (const std::string& folder : flags.GetStrings("negatives")) {
    StatusOr<std::vector<LabelledImage>> images =
        LoadImageFolder(folder, static_cast<int>(max_side), *channel, gate_channel);
    if (!images.ok()) {
      std::cerr << "train-detector: " << images.status().message() << "\n";
      return 1;
    }
    for (auto& image : *images) negative_images.push_back(std::move(image));
  }

  AugmentationOptions augmentation;
  augmentation.jittered_copies = static_cast<int>(copies);
  augmentation.max_rotation_degrees = max_rotation_degrees;
  // The samples of a box; with a gate, only those whose twin in the gate's channel (the same
  // jitter, from a copy of the generator) the gate accepts: what the second look will be shown.
  int gated_out = 0;
  auto samples_of = [&](const LabelledImage& image, const cv::Rect2d& box, const AugmentationOptions& jitter,
                        std::mt19937_64& rng) {
    if (!gate) return MakePositiveSamples(image.prepared.pixels, box, *window, jitter, rng);
    std::mt19937_64 twin = rng;
    std::vector<cv::Mat> samples = MakePositiveSamples(image.prepared.pixels, box, *window, jitter, rng);
    const std::vector<cv::Mat> gate_samples =
        MakePositiveSamples(image.second.pixels, box, cv::Size(gate->window_width, gate->window_height), jitter, twin);
    std::vector<cv::Mat> kept;
    for (std::size_t k = 0; k < samples.size() && k < gate_samples.size(); ++k) {
      cv::Mat integral;
      cv::integral(gate_samples[k], integral, CV_32S);
      if (EvaluateWindow(*gate, integral, 0, 0).accepted(*gate)) {
        kept.push_back(std::move(samples[k]));
      } else {
        ++gated_out;
      }
    }
    return kept;
  };
  std::vector<cv::Mat> positives;
  int boxes = 0, small_boxes = 0, flat_samples = 0;
  constexpr double kMinSampleContrast = 6.0;  // grey levels of standard deviation
  const int min_box_side = std::min(window->width, window->height) / 2;
  for (std::size_t i = 0; i < positive_images.size(); ++i) {
    std::mt19937_64 rng(options.seed * 1000003ull + i);
    augmentation.jittered_copies = copies_of_image[i];
    for (const cv::Rect2d& box : positive_images[i].boxes) {
      ++boxes;
      if (box.width < min_box_side || box.height < min_box_side) {
        ++small_boxes;  // too small to show what the window must learn
        continue;
      }
      for (cv::Mat& sample : samples_of(positive_images[i], box, augmentation, rng)) {
        // A window without contrast gives every LBP code 255, as a bare wall does: no stage could
        // keep it without keeping every wall.
        cv::Scalar mean, deviation;
        cv::meanStdDev(sample, mean, deviation);
        if (deviation[0] < kMinSampleContrast) {
          ++flat_samples;
          continue;
        }
        positives.push_back(std::move(sample));
      }
    }
  }
  // Things that are not the object but look most like it: other classes' boxes, jittered alike.
  std::vector<cv::Mat> hard_negatives;
  std::vector<LabelledImage> hard_images;
  for (const std::string& folder : flags.GetStrings("hard-negatives")) {
    StatusOr<std::vector<LabelledImage>> images =
        LoadLabelledFolder(folder, 0, 1 << 20, static_cast<int>(max_side), *channel, gate_channel);
    if (!images.ok()) {
      std::cerr << "train-detector: " << images.status().message() << "\n";
      return 1;
    }
    for (auto& image : *images) {
      image.other_boxes.insert(image.other_boxes.end(), image.boxes.begin(), image.boxes.end());
      image.boxes.clear();
      hard_images.push_back(std::move(image));
    }
  }
  AugmentationOptions hard_augmentation;
  hard_augmentation.jittered_copies = 2;
  auto add_hard = [&](const LabelledImage& image, std::mt19937_64& rng) {
    for (const cv::Rect2d& box : image.other_boxes) {
      if (box.width < min_box_side || box.height < min_box_side) continue;
      for (cv::Mat& sample : samples_of(image, box, hard_augmentation, rng)) {
        hard_negatives.push_back(std::move(sample));
      }
    }
  };
  std::mt19937_64 hard_rng(options.seed * 7777ull + 1);
  for (const LabelledImage& image : positive_images) add_hard(image, hard_rng);
  for (const LabelledImage& image : hard_images) add_hard(image, hard_rng);
  if (boxes == 0) {
    std::cerr << "train-detector: the positives folders hold no labelled box\n";
    return 1;
  }
  std::vector<BackgroundImage> backgrounds;
  for (const LabelledImage& image : negative_images) {
    backgrounds.push_back({image.path, image.prepared.pixels, {}, image.second.pixels});
  }
  for (const LabelledImage& image : hard_images) backgrounds.push_back({image.path, image.prepared.pixels, {}, image.second.pixels});
  if (!flags.GetBool("no-masked-negatives")) {
    for (const LabelledImage& image : positive_images) {
      BackgroundImage background{image.path, image.prepared.pixels, {}, image.second.pixels};
      for (const cv::Rect2d& box : image.boxes) {
        // Masked generously: a window over part of the object is not a background either.
        background.object_boxes.push_back(cv::Rect(BoxAtWindowAspect(box, *window)));
      }
      backgrounds.push_back(std::move(background));
    }
  }
  if (backgrounds.empty()) {
    std::cerr << "train-detector: no images to mine negatives from (give --negatives)\n";
    return 1;
  }
  std::cerr << "train-detector: " << boxes << " boxes in " << positive_images.size() << " images (" << small_boxes
            << " smaller than " << min_box_side << " px left out) -> " << positives.size() << " positive samples ("
            << flat_samples << " without contrast left out); "
            << backgrounds.size() << " background images, " << hard_negatives.size()
            << " hard negatives from other objects' boxes";
  if (gate) std::cerr << "; " << gated_out << " samples the first look rejects left out";
  std::cerr << "\n";

  ThreadPool pool(static_cast<int>(threads));
  const ParallelFor parallel_for = [&pool](int count, const std::function<void(int)>& body) { pool.For(count, body); };
  StatusOr<TrainingResult> result = TrainLbpCascade(positives, hard_negatives, backgrounds, options, parallel_for, [](const StageReport& r) {
    std::fprintf(stderr,
                 "stage %2d: hit rate %.4f, false alarm %.4f, %3d features, %d positives, %d negatives "
                 "(background windows accepted before it: %.3g), %.1f s\n",
                 r.stage, r.hit_rate, r.false_alarm, r.weak_count, r.positives, r.negatives, r.acceptance_before,
                 r.seconds);
  }, gate ? &*gate : nullptr);
  if (!result.ok()) {
    std::cerr << "train-detector: " << result.status().message() << "\n";
    return 1;
  }
  result->cascade.channel = *channel;
  LbpCascade written;
  if (gate) {
    written = *gate;
    written.second_look = std::make_shared<LbpCascade>(result->cascade);
    if (min_neighbors > 0) written.min_neighbors = static_cast<int>(min_neighbors);
  } else {
    written = result->cascade;
    written.min_neighbors = static_cast<int>(min_neighbors);
  }
  {
    std::ofstream out(flags.GetString("out"), std::ios::binary);
    out << ToOpenCvXml(written);
    if (!out) {
      std::cerr << "train-detector: " << flags.GetString("out") << ": cannot write\n";
      return 1;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  double false_alarm = 1.0;
  for (const StageReport& r : result->stages) false_alarm *= r.false_alarm;
  int weak = 0;
  for (const LbpStage& stage : result->cascade.stages) weak += static_cast<int>(stage.stumps.size());
  nlohmann::json summary = {{"class", class_name},
                            {"out", flags.GetString("out")},
                            {"window", {window->width, window->height}},
                            {"channel", ToString(*channel)},
                            {"stages", result->cascade.stages.size()},
                            {"weak_classifiers", weak},
                            {"boxes", boxes},
                            {"positive_samples", positives.size()},
                            {"background_images", backgrounds.size()},
                            {"hard_negatives", hard_negatives.size()},
                            {"training_false_alarm_product", false_alarm},
                            {"stopped", result->stop_reason},
                            {"seed", options.seed},
                            {"threads", pool.size()},
                            {"seconds", seconds}};
  std::cout << summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (!flags.GetString("second-look").empty()) {
    // The same data and jitter on the other channel, gated by the model just written; the
    // operating point given applies to the pair, so it is written with the second look.
    std::vector<std::string> second;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      const bool with_value = a == "--second-look" || a == "--channel" || a == "--stages" || a == "--window";
      if (with_value) {
        ++i;
        continue;
      }
      if (a.rfind("--second-look=", 0) == 0 || a.rfind("--channel=", 0) == 0 || a.rfind("--stages=", 0) == 0 ||
          a.rfind("--window=", 0) == 0) {
        continue;
      }
      second.push_back(a);
    }
    second.insert(second.end(), {"--channel", flags.GetString("second-look"), "--second-look-of", flags.GetString("out"),
                                 "--stages", std::to_string(kSecondLookMaxStages)});
    std::cerr << "train-detector: the second look, on " << flags.GetString("second-look") << "\n";
    return RunTrainDetector(second);
  }
  return 0;
}

}  // namespace richmap::cli
