#include "mapping/detection/lbp_cascade.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace richmap {

std::vector<LbpFeature> AllLbpFeatures(int window_width, int window_height) {
  std::vector<LbpFeature> features;
  for (int block_width = 1; 3 * block_width <= window_width; ++block_width) {
    for (int block_height = 1; 3 * block_height <= window_height; ++block_height) {
      for (int y = 0; y + 3 * block_height <= window_height; ++y) {
        for (int x = 0; x + 3 * block_width <= window_width; ++x) {
          features.push_back({x, y, block_width, block_height});
        }
      }
    }
  }
  return features;
}

int LbpCode(const cv::Mat& integral, const LbpFeature& f, int x0, int y0) {
  // The 4x4 corner points of the 3x3 blocks; p[j][i] is column i, row j.
  int p[4][4];
  for (int j = 0; j < 4; ++j) {
    const int* row = integral.ptr<int>(y0 + f.y + j * f.block_height);
    for (int i = 0; i < 4; ++i) p[j][i] = row[x0 + f.x + i * f.block_width];
  }
  auto block = [&](int i, int j) { return p[j][i] - p[j][i + 1] - p[j + 1][i] + p[j + 1][i + 1]; };
  const int centre = block(1, 1);
  return (block(0, 0) >= centre ? 128 : 0) | (block(1, 0) >= centre ? 64 : 0) | (block(2, 0) >= centre ? 32 : 0) |
         (block(2, 1) >= centre ? 16 : 0) | (block(2, 2) >= centre ? 8 : 0) | (block(1, 2) >= centre ? 4 : 0) |
         (block(0, 2) >= centre ? 2 : 0) | (block(0, 1) >= centre ? 1 : 0);
}

CascadeVerdict EvaluateWindow(const LbpCascade& cascade, const cv::Mat& integral, int x0, int y0) {
  CascadeVerdict verdict;
  for (const LbpStage& stage : cascade.stages) {
    double sum = 0.0;
    for (const LbpStump& stump : stage.stumps) {
      sum += stump.Value(LbpCode(integral, cascade.features[stump.feature], x0, y0));
    }
    verdict.last_sum = sum;
    if (sum < EffectiveThreshold(stage.threshold)) return verdict;
    ++verdict.stages_passed;
  }
  return verdict;
}

bool SecondLookAccepts(const LbpCascade& look, const cv::Mat& pixels, const cv::Rect& window) {
  const cv::Rect inside = window & cv::Rect(0, 0, pixels.cols, pixels.rows);
  if (inside.width < 3 || inside.height < 3 || look.stages.empty()) return false;
  cv::Mat patch, integral;
  cv::resize(pixels(inside), patch, cv::Size(look.window_width, look.window_height), 0, 0, cv::INTER_AREA);
  cv::integral(patch, integral, CV_32S);
  return EvaluateWindow(look, integral, 0, 0).accepted(look);
}

namespace {

// Round-trips a float through text exactly (9 significant digits).
std::string FloatText(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9e", value);
  return buffer;
}

}  // namespace

const char* ToString(CascadeChannel channel) {
  switch (channel) {
    case CascadeChannel::kGrey: return "grey";
    case CascadeChannel::kRedness: return "redness";
  }
  return "unknown";
}

StatusOr<CascadeChannel> CascadeChannelFromString(const std::string& name) {
  for (CascadeChannel c : {CascadeChannel::kGrey, CascadeChannel::kRedness}) {
    if (name == ToString(c)) return c;
  }
  return Status::Error("unknown channel '" + name + "' (grey or redness)");
}

StatusOr<CascadeTraits> CascadeTraitsOf(const cv::FileStorage& storage) {
  CascadeTraits traits;
  const cv::FileNode channel = storage["richmap_channel"];
  if (!channel.empty()) {
    if (!channel.isString()) return Status::Error("<richmap_channel> is not a name");
    StatusOr<CascadeChannel> named = CascadeChannelFromString(static_cast<std::string>(channel));
    if (!named.ok()) return named.status();
    traits.channel = *named;
  }
  const cv::FileNode neighbours = storage["richmap_min_neighbors"];
  if (!neighbours.empty()) {
    if (!neighbours.isInt() || static_cast<int>(neighbours) < 1 || static_cast<int>(neighbours) > 50) {
      return Status::Error("<richmap_min_neighbors> is not a whole number in 1..50");
    }
    traits.min_neighbors = static_cast<int>(neighbours);
  }
  return traits;
}

StatusOr<CascadeTraits> CascadeTraitsOfXml(const std::string& xml_text) {
  try {
    cv::FileStorage storage(xml_text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened()) return Status::Error("not readable as OpenCV XML");
    return CascadeTraitsOf(storage);
  } catch (const cv::Exception& e) {
    return Status::Error(std::string("cannot read the cascade: ") + e.what());
  }
}

namespace {

// The body of OpenCV's <cascade> node, the tags from <stageType> to <features>, under `tag`.
void WriteCascadeNode(std::ostringstream& out, const LbpCascade& cascade, const std::string& tag) {
  // Only the features some stump uses are written, renumbered in order of first use.
  std::map<int, int> renumbered;
  std::vector<int> used;
  for (const LbpStage& stage : cascade.stages) {
    for (const LbpStump& stump : stage.stumps) {
      if (renumbered.emplace(stump.feature, static_cast<int>(used.size())).second) used.push_back(stump.feature);
    }
  }
  out << "<" << tag << ">\n"
      << "  <stageType>BOOST</stageType>\n  <featureType>LBP</featureType>\n"
      << "  <height>" << cascade.window_height << "</height>\n  <width>" << cascade.window_width << "</width>\n"
      << "  <stageParams>\n    <boostType>GAB</boostType>\n"
      << "    <minHitRate>" << FloatText(cascade.training.min_hit_rate) << "</minHitRate>\n"
      << "    <maxFalseAlarm>" << FloatText(cascade.training.max_false_alarm) << "</maxFalseAlarm>\n"
      << "    <weightTrimRate>" << FloatText(cascade.training.weight_trim_rate) << "</weightTrimRate>\n"
      << "    <maxDepth>1</maxDepth>\n    <maxWeakCount>" << cascade.training.max_weak_count
      << "</maxWeakCount></stageParams>\n"
      << "  <featureParams>\n    <maxCatCount>256</maxCatCount>\n    <featSize>1</featSize></featureParams>\n"
      << "  <stageNum>" << cascade.stages.size() << "</stageNum>\n  <stages>\n";
  for (std::size_t s = 0; s < cascade.stages.size(); ++s) {
    const LbpStage& stage = cascade.stages[s];
    out << "    <!-- stage " << s << " -->\n    <_>\n      <maxWeakCount>" << stage.stumps.size()
        << "</maxWeakCount>\n      <stageThreshold>" << FloatText(stage.threshold)
        << "</stageThreshold>\n      <weakClassifiers>\n";
    for (const LbpStump& stump : stage.stumps) {
      out << "        <_>\n          <internalNodes>\n            0 -1 " << renumbered.at(stump.feature);
      for (std::uint32_t word : stump.left_codes) out << ' ' << static_cast<std::int32_t>(word);
      out << "</internalNodes>\n          <leafValues>\n            " << FloatText(stump.left_value) << ' '
          << FloatText(stump.right_value) << "</leafValues></_>\n";
    }
    out << "      </weakClassifiers></_>\n";
  }
  out << "  </stages>\n  <features>\n";
  for (int index : used) {
    const LbpFeature& f = cascade.features[index];
    out << "    <_>\n      <rect>\n        " << f.x << ' ' << f.y << ' ' << f.block_width << ' ' << f.block_height
        << "</rect></_>\n";
  }
  out << "  </features>\n";
  if (tag != "cascade") out << "  <channel>" << ToString(cascade.channel) << "</channel>\n";
  out << "</" << tag << ">\n";
}

// Window, features and stages of a node written as above; throws cv::Exception on a node
// OpenCV cannot convert.
Status ReadCascadeNode(const cv::FileNode& root, LbpCascade* cascade) {
  if (static_cast<std::string>(root["featureType"]) != "LBP") return Status::Error("not an LBP cascade (featureType)");
  if (static_cast<std::string>(root["stageType"]) != "BOOST") return Status::Error("not a boosted cascade (stageType)");
  cascade->window_width = static_cast<int>(root["width"]);
  cascade->window_height = static_cast<int>(root["height"]);
  if (cascade->window_width < 3 || cascade->window_height < 3 || cascade->window_width > 512 ||
      cascade->window_height > 512) {
    return Status::Error("window size out of 3..512");
  }
  const cv::FileNode features = root["features"];
  for (const cv::FileNode& node : features) {
    std::vector<int> rect;
    node["rect"] >> rect;
    if (rect.size() != 4) return Status::Error("feature " + std::to_string(cascade->features.size()) + ": rect needs 4 numbers");
    const LbpFeature f{rect[0], rect[1], rect[2], rect[3]};
    if (f.x < 0 || f.y < 0 || f.block_width < 1 || f.block_height < 1 ||
        f.x + 3 * f.block_width > cascade->window_width || f.y + 3 * f.block_height > cascade->window_height) {
      return Status::Error("feature " + std::to_string(cascade->features.size()) + ": does not fit the window");
    }
    cascade->features.push_back(f);
  }
  const cv::FileNode stages = root["stages"];
  if (stages.empty()) return Status::Error("no stages");
  for (const cv::FileNode& stage_node : stages) {
    LbpStage stage;
    const std::string name = "stage " + std::to_string(cascade->stages.size());
    stage.threshold = static_cast<float>(stage_node["stageThreshold"]);
    for (const cv::FileNode& weak : stage_node["weakClassifiers"]) {
      std::vector<int> nodes;
      std::vector<float> leaves;
      weak["internalNodes"] >> nodes;
      weak["leafValues"] >> leaves;
      if (nodes.size() != 11 || leaves.size() != 2) return Status::Error(name + ": not a stump of 256 categories");
      LbpStump stump;
      stump.feature = nodes[2];
      if (stump.feature < 0 || stump.feature >= static_cast<int>(cascade->features.size())) {
        return Status::Error(name + ": feature index out of range");
      }
      for (int k = 0; k < 8; ++k) stump.left_codes[k] = static_cast<std::uint32_t>(nodes[3 + k]);
      stump.left_value = leaves[0];
      stump.right_value = leaves[1];
      stage.stumps.push_back(stump);
    }
    if (stage.stumps.empty()) return Status::Error(name + ": no weak classifiers");
    cascade->stages.push_back(std::move(stage));
  }
  return Status::Ok();
}

}  // namespace

std::string ToOpenCvXml(const LbpCascade& cascade) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
         "<!-- MB-LBP cascade written by richmap train-detector; loads in OpenCV's cv::CascadeClassifier. -->\n"
         "<opencv_storage>\n";
  WriteCascadeNode(out, cascade, "cascade");
  if (cascade.channel != CascadeChannel::kGrey) {
    out << "<richmap_channel>" << ToString(cascade.channel) << "</richmap_channel>\n";
  }
  if (cascade.min_neighbors > 0) out << "<richmap_min_neighbors>" << cascade.min_neighbors << "</richmap_min_neighbors>\n";
  if (cascade.second_look) {
    out << "<!-- The second look: run by richmap on each window the cascade above accepts; OpenCV does not read it. -->\n";
    WriteCascadeNode(out, *cascade.second_look, "richmap_second_look");
  }
  out << "</opencv_storage>\n";
  return out.str();
}

StatusOr<LbpCascade> FromOpenCvXml(const std::string& xml_text) {
  if (xml_text.find("<cascade") == std::string::npos) return Status::Error("not an OpenCV cascade: no <cascade> node");
  LbpCascade cascade;
  try {
    cv::FileStorage storage(xml_text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened()) return Status::Error("not readable as OpenCV XML");
    const cv::FileNode root = storage["cascade"];
    if (root.empty()) return Status::Error("not an OpenCV cascade: no <cascade> node");
    StatusOr<CascadeTraits> traits = CascadeTraitsOf(storage);
    if (!traits.ok()) return traits.status();
    cascade.channel = traits->channel;
    cascade.min_neighbors = traits->min_neighbors;
    if (Status s = ReadCascadeNode(root, &cascade); !s.ok()) return s;
    const cv::FileNode second = storage["richmap_second_look"];
    if (!second.empty()) {
      auto look = std::make_shared<LbpCascade>();
      if (Status s = ReadCascadeNode(second, look.get()); !s.ok()) return Status::Error("<richmap_second_look>: " + s.message());
      if (!second["channel"].isString()) return Status::Error("<richmap_second_look>: <channel> is not a name");
      StatusOr<CascadeChannel> channel = CascadeChannelFromString(static_cast<std::string>(second["channel"]));
      if (!channel.ok()) return Status::Error("<richmap_second_look>: " + channel.status().message());
      look->channel = *channel;
      cascade.second_look = std::move(look);
    }
  } catch (const cv::Exception& e) {
    return Status::Error(std::string("cannot read the cascade: ") + e.what());
  } catch (const std::exception& e) {
    return Status::Error(std::string("cannot read the cascade: ") + e.what());
  }
  return cascade;
}

}  // namespace richmap
