#include "mapping/detection/lbp_cascade.h"

#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "mapping/detection/cascade_trainer.h"
#include "mapping/detection/detection_scoring.h"
#include "mapping/detection/object_detector.h"
#include "mapping/detection/training_samples.h"

namespace richmap {
namespace {

// A textured background: blurred noise with a few random bars and blobs.
cv::Mat Clutter(cv::Size size, std::mt19937_64& rng) {
  cv::Mat image(size, CV_8UC1);
  cv::RNG cv_rng(rng());
  cv_rng.fill(image, cv::RNG::UNIFORM, 40, 210);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 2.0);
  std::uniform_int_distribution<int> x(0, size.width - 1), y(0, size.height - 1), grey(0, 255);
  for (int k = 0; k < size.area() / 900; ++k) {
    cv::line(image, {x(rng), y(rng)}, {x(rng), y(rng)}, cv::Scalar(grey(rng)), 1 + k % 3);
    cv::circle(image, {x(rng), y(rng)}, 2 + k % 7, cv::Scalar(grey(rng)), cv::FILLED);
  }
  return image;
}

// The "object": a dark upright capsule with a light band, as an extinguisher's body and label.
void DrawObject(cv::Mat& image, cv::Rect box) {
  const int r = box.width / 2;
  cv::rectangle(image, cv::Rect(box.x, box.y + r, box.width, box.height - 2 * r), cv::Scalar(35), cv::FILLED);
  cv::circle(image, {box.x + r, box.y + r}, r, cv::Scalar(35), cv::FILLED);
  cv::circle(image, {box.x + r, box.y + box.height - r}, r, cv::Scalar(35), cv::FILLED);
  cv::rectangle(image, cv::Rect(box.x + 1, box.y + box.height * 2 / 5, box.width - 2, box.height / 5), cv::Scalar(230),
                cv::FILLED);
}

struct SyntheticSet {
  std::vector<cv::Mat> positives;
  std::vector<BackgroundImage> backgrounds;
};

SyntheticSet MakeSet(cv::Size window, int objects, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  SyntheticSet set;
  for (int i = 0; i < objects; ++i) {
    cv::Mat scene = Clutter({96, 96}, rng);
    std::uniform_int_distribution<int> scale(0, 8);
    const int w = 14 + scale(rng), h = 2 * w + scale(rng) / 3;
    const cv::Rect box(30, 20, w, h);
    DrawObject(scene, box);
    AugmentationOptions augmentation;
    augmentation.jittered_copies = 2;
    for (cv::Mat& sample : MakePositiveSamples(scene, cv::Rect2d(box), window, augmentation, rng)) {
      set.positives.push_back(std::move(sample));
    }
  }
  for (int i = 0; i < 12; ++i) set.backgrounds.push_back({"clutter " + std::to_string(i), Clutter({160, 120}, rng), {}});
  return set;
}

TrainingResult TrainSmall(cv::Size window, int stages) {
  const SyntheticSet set = MakeSet(window, 120, 7);
  CascadeTrainerOptions options;
  options.window_width = window.width;
  options.window_height = window.height;
  options.stages = stages;
  options.max_weak_per_stage = 20;
  StatusOr<TrainingResult> result = TrainLbpCascade(set.positives, {}, set.backgrounds, options, SequentialFor, {});
  REQUIRE(result.ok());
  return *result;
}

cv::CascadeClassifier LoadInOpenCv(const std::string& xml) {
  cv::FileStorage storage(xml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  cv::CascadeClassifier classifier;
  REQUIRE(storage.isOpened());
  REQUIRE(classifier.read(storage.getFirstTopLevelNode()));
  REQUIRE(!classifier.empty());
  return classifier;
}

TEST_CASE("A trained cascade loads in OpenCV's CascadeClassifier and accepts exactly the windows ours does",
          "[mapping][detection]") {
  const cv::Size window(12, 24);
  const TrainingResult result = TrainSmall(window, 4);
  REQUIRE(result.cascade.stages.size() >= 2);
  const std::string xml = ToOpenCvXml(result.cascade);
  cv::CascadeClassifier opencv = LoadInOpenCv(xml);
  CHECK(opencv.getOriginalWindowSize() == window);
  CHECK(opencv.getFeatureType() == 1);  // OpenCV's FeatureEvaluator::LBP

  // Scenes with objects among clutter: at scale 1 OpenCV tries every second position, and skips
  // the next one after a window its first stage rejects; its raw candidates must be exactly the
  // positions our evaluator accepts in that same scan.
  std::mt19937_64 rng(99);
  int accepted_total = 0, checked_windows = 0;
  for (int scene_index = 0; scene_index < 6; ++scene_index) {
    cv::Mat scene = Clutter({120, 90}, rng);
    DrawObject(scene, cv::Rect(20 + scene_index * 7, 15, 12, 24));
    DrawObject(scene, cv::Rect(70, 40 - scene_index * 3, 12, 24));
    std::vector<cv::Rect> found;
    std::vector<int> neighbours;
    opencv.detectMultiScale(scene, found, neighbours, 1.1, 0, 0, window, window);
    std::set<std::pair<int, int>> from_opencv;
    for (const cv::Rect& r : found) {
      REQUIRE(r.size() == window);
      from_opencv.insert({r.x, r.y});
    }
    cv::Mat integral;
    cv::integral(scene, integral, CV_32S);
    std::set<std::pair<int, int>> ours;
    for (int y = 0; y + window.height <= scene.rows; y += 2) {
      for (int x = 0; x + window.width <= scene.cols; x += 2) {
        ++checked_windows;
        const CascadeVerdict verdict = EvaluateWindow(result.cascade, integral, x, y);
        if (verdict.accepted(result.cascade)) ours.insert({x, y});
        if (verdict.stages_passed == 0) x += 2;
      }
    }
    std::ostringstream diff;
    for (const auto& p : ours) {
      if (!from_opencv.count(p)) diff << " ours-only(" << p.first << "," << p.second << ")";
    }
    for (const auto& p : from_opencv) {
      if (!ours.count(p)) diff << " opencv-only(" << p.first << "," << p.second << ")";
    }
    INFO("scene " << scene_index << ":" << diff.str());
    CHECK(ours == from_opencv);
    accepted_total += static_cast<int>(ours.size());
  }
  INFO("accepted " << accepted_total << " of " << checked_windows << " windows");
  CHECK(accepted_total > 0);                     // the objects are found...
  CHECK(accepted_total < checked_windows / 10);  // ...and most of the clutter is not
}

TEST_CASE("The cascade XML reads back as written, and foreign or truncated XML is refused with a reason",
          "[mapping][detection]") {
  const TrainingResult result = TrainSmall({12, 24}, 2);
  const std::string xml = ToOpenCvXml(result.cascade);
  StatusOr<LbpCascade> back = FromOpenCvXml(xml);
  REQUIRE(back.ok());
  REQUIRE(back->stages.size() == result.cascade.stages.size());
  for (std::size_t s = 0; s < back->stages.size(); ++s) {
    CHECK(back->stages[s].threshold == result.cascade.stages[s].threshold);
    REQUIRE(back->stages[s].stumps.size() == result.cascade.stages[s].stumps.size());
    for (std::size_t k = 0; k < back->stages[s].stumps.size(); ++k) {
      const LbpStump& a = back->stages[s].stumps[k];
      const LbpStump& b = result.cascade.stages[s].stumps[k];
      CHECK(back->features[a.feature] == result.cascade.features[b.feature]);
      CHECK(a.left_codes == b.left_codes);
      CHECK(a.left_value == b.left_value);
      CHECK(a.right_value == b.right_value);
    }
  }
  CHECK_THAT(FromOpenCvXml("<opencv_storage><x>1</x></opencv_storage>").status().message(),
             Catch::Contains("no <cascade>"));
  CHECK(!FromOpenCvXml(xml.substr(0, xml.size() / 2)).ok());
  const std::string haar = "<?xml version=\"1.0\"?>\n<opencv_storage>\n<cascade>\n<stageType>BOOST</stageType>\n"
                           "<featureType>HAAR</featureType>\n<height>24</height>\n<width>24</width>\n</cascade>\n"
                           "</opencv_storage>\n";
  CHECK_THAT(FromOpenCvXml(haar).status().message(), Catch::Contains("not an LBP"));
  // The detector's own loader refuses the same files without crashing.
  CHECK(!CascadeDetector::FromXml(xml.substr(0, xml.size() / 2), ObjectClass::kGasCylinder, {}).ok());
  CHECK(!CascadeDetector::FromXml("garbage", ObjectClass::kGasCylinder, {}).ok());
}

// A decoy: in the first look's channel just like the object, in the second one unlike it (a
// light capsule with a dark band, as a red painted digit is red as an extinguisher is, but not
// shaped like one in grey).
void DrawDecoy(cv::Mat& image, cv::Rect box) {
  const int r = box.width / 2;
  cv::rectangle(image, cv::Rect(box.x, box.y + r, box.width, box.height - 2 * r), cv::Scalar(225), cv::FILLED);
  cv::circle(image, {box.x + r, box.y + r}, r, cv::Scalar(225), cv::FILLED);
  cv::circle(image, {box.x + r, box.y + box.height - r}, r, cv::Scalar(225), cv::FILLED);
  cv::rectangle(image, cv::Rect(box.x, box.y + box.height / 5, box.width, box.height / 8), cv::Scalar(30), cv::FILLED);
}

// The same scene in two channels: objects alike in both, decoys as objects in the first only.
struct TwoChannelScene {
  cv::Mat first, second;
};
TwoChannelScene SceneWith(const std::vector<cv::Rect>& objects, const std::vector<cv::Rect>& decoys, std::mt19937_64& rng) {
  TwoChannelScene scene;
  scene.first = Clutter({160, 120}, rng);
  scene.second = scene.first.clone();
  for (const cv::Rect& box : objects) {
    DrawObject(scene.first, box);
    DrawObject(scene.second, box);
  }
  for (const cv::Rect& box : decoys) {
    DrawObject(scene.first, box);
    DrawDecoy(scene.second, box);
  }
  return scene;
}

TEST_CASE("A second look trained on the first look's false alarms rejects decoys the first look takes, keeps the objects, "
          "and is written so that stock OpenCV still runs the first look",
          "[mapping][detection]") {
  const cv::Size window(12, 24);
  const LbpCascade first = TrainSmall(window, 4).cascade;
  // Backgrounds full of decoys, where the first look fires.
  std::mt19937_64 rng(5);
  std::vector<BackgroundImage> backgrounds;
  for (int i = 0; i < 12; ++i) {
    const TwoChannelScene scene = SceneWith({}, {{20, 20, 14, 28}, {70, 40, 16, 33}, {120, 10, 18, 37}}, rng);
    backgrounds.push_back({"decoys " + std::to_string(i), scene.second, {}, scene.first});
  }
  const SyntheticSet objects = MakeSet(window, 120, 7);  // the object looks alike in both channels
  CascadeTrainerOptions options;
  options.window_width = window.width;
  options.window_height = window.height;
  options.stages = 3;
  options.max_weak_per_stage = 20;
  options.negatives_per_stage = 200;
  StatusOr<TrainingResult> trained =
      TrainLbpCascade(objects.positives, {}, backgrounds, options, SequentialFor, {}, &first);
  REQUIRE(trained.ok());
  LbpCascade both = first;
  both.second_look = std::make_shared<LbpCascade>(trained->cascade);

  // Written and read back with its second look; stock OpenCV reads the first look.
  const std::string xml = ToOpenCvXml(both);
  StatusOr<LbpCascade> back = FromOpenCvXml(xml);
  REQUIRE(back.ok());
  REQUIRE(back->second_look != nullptr);
  CHECK(back->second_look->stages.size() == trained->cascade.stages.size());
  CHECK(back->stages.size() == first.stages.size());
  cv::CascadeClassifier opencv = LoadInOpenCv(xml);
  CHECK(opencv.getOriginalWindowSize() == window);

  // Fresh scenes: each has one object and one decoy.
  CascadeDetectorOptions detector_options;
  detector_options.min_neighbors = 1;
  detector_options.min_size_pixels = 12;
  StatusOr<std::unique_ptr<CascadeDetector>> detector = CascadeDetector::FromXml(xml, ObjectClass::kFireExtinguisher, detector_options);
  REQUIRE(detector.ok());
  REQUIRE((*detector)->second_look() != nullptr);
  int objects_first = 0, decoys_first = 0, objects_both = 0, decoys_both = 0;
  const int scenes = 10;
  for (int i = 0; i < scenes; ++i) {
    const cv::Rect object(20 + 3 * i, 30, 14, 28), decoy(100, 20 + 2 * i, 14, 28);
    const TwoChannelScene scene = SceneWith({object}, {decoy}, rng);
    auto hits = [](const std::vector<cv::Rect>& boxes, const cv::Rect& truth) {
      for (const cv::Rect& b : boxes) {
        if (IntersectionOverUnion(cv::Rect2d(b), cv::Rect2d(truth)) >= 0.4) return 1;
      }
      return 0;
    };
    std::vector<cv::Rect> found;
    std::vector<int> neighbours;
    opencv.detectMultiScale(scene.first, found, neighbours, 1.1, 1, 0, cv::Size(12, 12));
    objects_first += hits(found, object);
    decoys_first += hits(found, decoy);
    StatusOr<std::vector<Detection>> detected = (*detector)->DetectPrepared(scene.first, scene.second);
    REQUIRE(detected.ok());
    std::vector<cv::Rect> boxes;
    for (const Detection& d : *detected) boxes.push_back(cv::Rect(d.box_pixels));
    objects_both += hits(boxes, object);
    decoys_both += hits(boxes, decoy);
  }
  INFO("first look: " << objects_first << " objects, " << decoys_first << " decoys; with the second look: "
                      << objects_both << " objects, " << decoys_both << " decoys, of " << scenes);
  CHECK(decoys_first >= scenes - 2);     // the first look alone takes the decoys...
  CHECK(decoys_both <= 1);               // ...the second look turns them away...
  CHECK(objects_both >= objects_first - 1);  // ...and keeps the objects
  CHECK(objects_both >= scenes - 2);
  // Without the second channel the detector says what it needs.
  CHECK_THAT((*detector)->DetectPrepared(Clutter({160, 120}, rng)).status().message(), Catch::Contains("second look"));
}

TEST_CASE("A redness cascade names its channel in the XML, loads in stock OpenCV, and sees red, not skin or grey",
          "[mapping][detection]") {
  TrainingResult result = TrainSmall({12, 24}, 2);
  result.cascade.channel = CascadeChannel::kRedness;
  const std::string xml = ToOpenCvXml(result.cascade);
  StatusOr<LbpCascade> back = FromOpenCvXml(xml);
  REQUIRE(back.ok());
  CHECK(back->channel == CascadeChannel::kRedness);
  {
    cv::CascadeClassifier opencv;  // the extra node is after <cascade>, which is all OpenCV reads
    cv::FileStorage storage(xml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    REQUIRE(opencv.read(storage.getFirstTopLevelNode()));
    CHECK(opencv.getOriginalWindowSize() == cv::Size(12, 24));
  }
  StatusOr<std::unique_ptr<CascadeDetector>> detector = CascadeDetector::FromXml(xml, ObjectClass::kFireExtinguisher, {});
  REQUIRE(detector.ok());
  CHECK((*detector)->channel() == CascadeChannel::kRedness);
  // A grey model says nothing, as OpenCV's own files.
  CHECK(CascadeTraitsOfXml(ToOpenCvXml(TrainSmall({12, 24}, 2).cascade))->channel == CascadeChannel::kGrey);
  std::string foreign = xml;
  foreign.replace(foreign.find(">redness<"), 9, ">infrared<");
  CHECK_THAT(FromOpenCvXml(foreign).status().message(), Catch::Contains("infrared"));
  CHECK(!CascadeDetector::FromXml(foreign, ObjectClass::kFireExtinguisher, {}).ok());

  // Painted red (lit and in shade) is bright; skin, wood, pink, white, black and grey are 0.
  const std::vector<cv::Vec3b> colours_bgr = {{40, 35, 200}, {30, 25, 110}, {140, 172, 224}, {60, 100, 150},
                                              {180, 150, 255}, {250, 250, 250}, {10, 10, 10}, {128, 128, 128}};
  cv::Mat image(1, static_cast<int>(colours_bgr.size()), CV_8UC3);
  for (std::size_t k = 0; k < colours_bgr.size(); ++k) image.at<cv::Vec3b>(0, static_cast<int>(k)) = colours_bgr[k];
  const cv::Mat redness = PrepareForDetection(image, 0, CascadeChannel::kRedness).pixels;
  REQUIRE(redness.type() == CV_8UC1);
  CHECK(redness.at<std::uint8_t>(0, 0) == 255);
  CHECK(redness.at<std::uint8_t>(0, 1) == 255);
  for (int k = 2; k < redness.cols; ++k) {
    INFO("colour " << k);
    CHECK(redness.at<std::uint8_t>(0, k) == 0);
  }
  cv::Mat grey(4, 4, CV_8UC1, cv::Scalar(200));
  CHECK(cv::countNonZero(PrepareForDetection(grey, 0, CascadeChannel::kRedness).pixels) == 0);
}

TEST_CASE("A cascade can carry its operating point: the detector runs at it unless the caller chose one",
          "[mapping][detection]") {
  TrainingResult result = TrainSmall({12, 24}, 2);
  result.cascade.min_neighbors = 6;
  const std::string xml = ToOpenCvXml(result.cascade);
  CHECK(FromOpenCvXml(xml)->min_neighbors == 6);
  CHECK(CascadeTraitsOfXml(xml)->min_neighbors == 6);
  {
    cv::CascadeClassifier opencv;  // stock OpenCV still reads it
    cv::FileStorage storage(xml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    REQUIRE(opencv.read(storage.getFirstTopLevelNode()));
  }
  CascadeDetectorOptions defaults;
  CHECK((*CascadeDetector::FromXml(xml, ObjectClass::kGasCylinder, defaults))->min_neighbors() == 6);
  CascadeDetectorOptions chosen;
  chosen.min_neighbors = 2;
  chosen.min_neighbors_from_model = false;
  CHECK((*CascadeDetector::FromXml(xml, ObjectClass::kGasCylinder, chosen))->min_neighbors() == 2);
  // None named: the caller's default.
  CHECK((*CascadeDetector::FromXml(ToOpenCvXml(TrainSmall({12, 24}, 2).cascade), ObjectClass::kGasCylinder, defaults))
            ->min_neighbors() == defaults.min_neighbors);
  std::string bad = xml;
  bad.replace(bad.find(">6<"), 3, ">-1<");
  CHECK_THAT(CascadeDetector::FromXml(bad, ObjectClass::kGasCylinder, defaults).status().message(),
             Catch::Contains("richmap_min_neighbors"));
}

TEST_CASE("Training stops with a reason when the positives are too few or the window does not fit",
          "[mapping][detection]") {
  std::mt19937_64 rng(3);
  std::vector<cv::Mat> few(5, cv::Mat(24, 12, CV_8UC1, cv::Scalar(100)));
  std::vector<BackgroundImage> backgrounds = {{"b", Clutter({100, 100}, rng), {}}};
  CascadeTrainerOptions options;
  options.window_width = 12;
  options.window_height = 24;
  CHECK_THAT(TrainLbpCascade(few, {}, backgrounds, options, SequentialFor, {}).status().message(),
             Catch::Contains("at least 20 are needed"));
  std::vector<cv::Mat> enough(30, cv::Mat(24, 12, CV_8UC1, cv::Scalar(100)));
  std::vector<BackgroundImage> tiny = {{"tiny", cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), {}}};
  CHECK_THAT(TrainLbpCascade(enough, {}, tiny, options, SequentialFor, {}).status().message(),
             Catch::Contains("as large as the window"));
  std::vector<cv::Mat> wrong(30, cv::Mat(20, 20, CV_8UC1, cv::Scalar(100)));
  CHECK_THAT(TrainLbpCascade(wrong, {}, backgrounds, options, SequentialFor, {}).status().message(),
             Catch::Contains("window's size"));
}

TEST_CASE("Scoring: image rates and IoU matching count each object once", "[mapping][detection]") {
  std::vector<ScoredImage> images(3);
  images[0] = {"a", true, {cv::Rect2d(0, 0, 10, 20)}, {cv::Rect2d(1, 1, 10, 20), cv::Rect2d(0, 0, 10, 19)}};
  images[1] = {"b", true, {cv::Rect2d(50, 50, 10, 20)}, {cv::Rect2d(0, 0, 5, 5)}};
  images[2] = {"c", false, {}, {cv::Rect2d(0, 0, 5, 5)}};
  const DetectionScores s = ScoreDetections(images, 0.5);
  CHECK(s.positive_images == 2);
  CHECK(s.positive_images_found == 1);
  CHECK(s.negative_images_with_detection == 1);
  CHECK(s.matched == 1);  // two boxes on one object: one match
  CHECK(s.detections == 4);
  CHECK(s.box_precision() == Approx(0.25));
  CHECK(s.image_false_positive_rate() == 1.0);
}

TEST_CASE("YOLO labels: bad lines and boxes outside the image are named", "[mapping][detection]") {
  REQUIRE(ParseYoloLabels("0 0.5 0.5 0.2 0.4\n\n0 0.1 0.1 0.1 0.1\r\n").ok());
  CHECK_THAT(ParseYoloLabels("0 0.5 0.5 0.2 0.4\n0 0.5 x 0.2 0.4\n").status().message(), Catch::Contains("line 2"));
  CHECK_THAT(ParseYoloLabels("0 0.5 0.5 0.2\n").status().message(), Catch::Contains("line 1"));
  CHECK_THAT(ParseYoloLabels("-1 0.5 0.5 0.2 0.4\n").status().message(), Catch::Contains("class"));
  CHECK(!YoloBoxPixels({0, 0.95, 0.5, 0.2, 0.2}, 100, 100).ok());
  CHECK(!YoloBoxPixels({0, 0.5, 0.5, 0.0, 0.2}, 100, 100).ok());
  StatusOr<cv::Rect2d> box = YoloBoxPixels({0, 0.5, 0.5, 0.2, 0.4}, 100, 50);
  REQUIRE(box.ok());
  CHECK(box->x == Approx(40));
  CHECK(box->height == Approx(20));
}

}  // namespace
}  // namespace richmap

namespace richmap {
namespace {

TEST_CASE("Every shipped model loads in stock cv::CascadeClassifier as an LBP cascade, and reads back in ours",
          "[mapping][detection]") {
  const std::string dir = std::string(RICHMAP_SOURCE_DIR) + "/models/";
  for (const char* name : {"fire_extinguisher.xml", "gas_cylinder.xml", "sim_fire_extinguisher.xml", "sim_gas_cylinder.xml"}) {
    INFO(name);
    cv::CascadeClassifier opencv;
    REQUIRE(opencv.load(dir + name));  // OpenCV reads the file itself, unmodified
    CHECK(opencv.getFeatureType() == 1);  // LBP
    std::ifstream in(dir + name);
    std::stringstream text;
    text << in.rdbuf();
    StatusOr<LbpCascade> ours = FromOpenCvXml(text.str());
    REQUIRE(ours.ok());
    CHECK(opencv.getOriginalWindowSize() == cv::Size(ours->window_width, ours->window_height));
    CHECK(ours->stages.size() >= 8);
  }
}

}  // namespace
}  // namespace richmap
