#include "mapping/detection/cascade_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include <opencv2/imgproc.hpp>

namespace richmap {

Status CascadeTrainerOptions::Validate() const {
  if (window_width < 6 || window_height < 6 || window_width > 128 || window_height > 128) {
    return Status::Error("window: each side must be 6..128 pixels");
  }
  if (stages < 1 || stages > 60) return Status::Error("stages: must be 1..60");
  if (!(min_hit_rate > 0.5 && min_hit_rate <= 1.0)) return Status::Error("min-hit-rate: must be in (0.5, 1]");
  if (!(max_false_alarm > 0.0 && max_false_alarm < 1.0)) return Status::Error("max-false-alarm: must be in (0, 1)");
  if (max_weak_per_stage < 1 || max_weak_per_stage > 1000) return Status::Error("max weak classifiers per stage: must be 1..1000");
  if (!(weight_trim_rate > 0.5 && weight_trim_rate <= 1.0)) return Status::Error("weight trim rate: must be in (0.5, 1]");
  if (negatives_per_stage < 0 || negatives_per_stage > 1'000'000) return Status::Error("negatives per stage: must be 0..1000000");
  if (max_windows_tried_per_stage < 1000) return Status::Error("windows tried per stage: must be at least 1000");
  if (!(pyramid_scale > 1.01 && pyramid_scale < 2.0)) return Status::Error("pyramid scale: must be in (1.01, 2)");
  return Status::Ok();
}

namespace {

struct PyramidLevel {
  cv::Mat grey, integral;  // of the gate's channel when there is a gate
  const cv::Mat* full = nullptr;  // with a gate: the image the samples come from, at full size
  double image_per_level = 1.0;        // image pixels per level pixel
  std::vector<cv::Rect> object_boxes;  // in level pixels
  long long windows = 0;               // top-left positions a window fits at
};

std::vector<PyramidLevel> BuildPyramids(const std::vector<BackgroundImage>& backgrounds, int window_width,
                                        int window_height, double pyramid_scale, bool gated,
                                        const ParallelFor& parallel_for) {
  std::vector<std::vector<PyramidLevel>> per_image(backgrounds.size());
  parallel_for(static_cast<int>(backgrounds.size()), [&](int i) {
    const BackgroundImage& background = backgrounds[i];
    const cv::Mat& walked = gated ? background.gate_pixels : background.grey;
    for (double factor = 1.0;; factor *= pyramid_scale) {
      const cv::Size size(static_cast<int>(std::lround(walked.cols / factor)),
                          static_cast<int>(std::lround(walked.rows / factor)));
      if (size.width < window_width || size.height < window_height) break;
      PyramidLevel level;
      if (factor == 1.0) {
        level.grey = walked;
      } else {
        cv::resize(walked, level.grey, size, 0, 0, cv::INTER_LINEAR);
      }
      if (gated) level.full = &background.grey;
      cv::integral(level.grey, level.integral, CV_32S);
      level.image_per_level = factor;
      for (const cv::Rect& box : background.object_boxes) {
        level.object_boxes.emplace_back(static_cast<int>(box.x / factor), static_cast<int>(box.y / factor),
                                        std::max(1, static_cast<int>(box.width / factor)),
                                        std::max(1, static_cast<int>(box.height / factor)));
      }
      level.windows = static_cast<long long>(size.width - window_width + 1) * (size.height - window_height + 1);
      per_image[i].push_back(std::move(level));
    }
  });
  std::vector<PyramidLevel> levels;
  for (auto& image_levels : per_image) {
    for (auto& level : image_levels) levels.push_back(std::move(level));
  }
  return levels;
}

// A window over (most of) an object, or holding (most of) one, is not a negative.
bool CoversObject(const cv::Rect& window, const std::vector<cv::Rect>& boxes) {
  for (const cv::Rect& box : boxes) {
    const double overlap = (window & box).area();
    if (overlap > 0.5 * std::min(window.area(), box.area())) return true;
  }
  return false;
}

struct MiningOutcome {
  std::vector<cv::Mat> windows;
  long long tried = 0;
  long long accepted = 0;
};

// Uniform over every window position of every level; deterministic for a seed whatever the
// number of threads (each chunk has its own generator and results are joined in chunk order).
// With a gate, windows (of the gate's size) are walked on the gate's channel, and a window the
// gate accepts is resampled from the full image for `cascade`.
MiningOutcome MineNegatives(const LbpCascade& cascade, const LbpCascade* gate, const std::vector<PyramidLevel>& levels,
                            int count, long long max_tried, std::uint64_t seed, const ParallelFor& parallel_for) {
  MiningOutcome outcome;
  std::vector<long long> cumulative(levels.size());
  long long total = 0;
  for (std::size_t i = 0; i < levels.size(); ++i) cumulative[i] = (total += levels[i].windows);
  if (total == 0 || count == 0) return outcome;
  const LbpCascade& walker = gate != nullptr ? *gate : cascade;
  const int w = walker.window_width, h = walker.window_height;
  constexpr int kChunks = 16;
  constexpr long long kTriesPerChunk = 1 << 16;
  for (std::uint64_t round = 0; static_cast<int>(outcome.windows.size()) < count && outcome.tried < max_tried; ++round) {
    std::vector<MiningOutcome> chunks(kChunks);
    parallel_for(kChunks, [&](int c) {
      std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + round * kChunks + static_cast<std::uint64_t>(c));
      std::uniform_int_distribution<long long> pick(0, total - 1);
      MiningOutcome& chunk = chunks[c];
      // Runs of neighbouring windows along a row: the integral image's lines stay in cache from
      // one window to the next, an order of magnitude faster than windows scattered at random.
      constexpr int kRun = 32, kStep = 2, kPerRun = 3;
      // Every chunk contributes alike, so even an easy stage's negatives come from all over.
      const int per_chunk = count / kChunks + 1;
      while (chunk.tried < kTriesPerChunk) {
        const long long index = pick(rng);
        const std::size_t l = std::upper_bound(cumulative.begin(), cumulative.end(), index) - cumulative.begin();
        const PyramidLevel& level = levels[l];
        const long long offset = index - (l == 0 ? 0 : cumulative[l - 1]);
        const int columns = level.grey.cols - w + 1;
        const int y = static_cast<int>(offset / columns);
        int taken_here = 0;  // a few per run: neighbours of one false alarm look alike
        for (int x = static_cast<int>(offset % columns), k = 0; x < columns && k < kRun && taken_here < kPerRun;
             x += kStep, ++k) {
          ++chunk.tried;
          if (CoversObject(cv::Rect(x, y, w, h), level.object_boxes)) continue;
          if (!EvaluateWindow(walker, level.integral, x, y).accepted(walker)) continue;
          cv::Mat sample;
          if (gate != nullptr) {
            const double f = level.image_per_level;
            const cv::Rect in_full(static_cast<int>(std::lround(x * f)), static_cast<int>(std::lround(y * f)),
                                   static_cast<int>(std::lround(w * f)), static_cast<int>(std::lround(h * f)));
            cv::Mat integral;
            cv::resize((*level.full)(in_full & cv::Rect(0, 0, level.full->cols, level.full->rows)), sample,
                       cv::Size(cascade.window_width, cascade.window_height), 0, 0, cv::INTER_AREA);
            cv::integral(sample, integral, CV_32S);
            if (!EvaluateWindow(cascade, integral, 0, 0).accepted(cascade)) continue;
          }
          ++chunk.accepted;
          if (static_cast<int>(chunk.windows.size()) < per_chunk) {
            chunk.windows.push_back(gate != nullptr ? sample : level.grey(cv::Rect(x, y, w, h)).clone());
            ++taken_here;
            x += 3 * kStep;
          }
        }
      }
    });
    for (MiningOutcome& chunk : chunks) {
      outcome.tried += chunk.tried;
      outcome.accepted += chunk.accepted;
      for (cv::Mat& window : chunk.windows) {
        if (static_cast<int>(outcome.windows.size()) < count) outcome.windows.push_back(std::move(window));
      }
    }
  }
  return outcome;
}

// codes[f * samples + s]: feature f's code on sample s.
std::vector<std::uint8_t> CodeTable(const std::vector<LbpFeature>& features, const std::vector<const cv::Mat*>& samples,
                                    const ParallelFor& parallel_for) {
  const std::size_t n = samples.size();
  std::vector<std::uint8_t> codes(features.size() * n);
  constexpr int kBlock = 64;
  const int blocks = static_cast<int>((n + kBlock - 1) / kBlock);
  parallel_for(blocks, [&](int b) {
    cv::Mat integral;
    for (std::size_t s = static_cast<std::size_t>(b) * kBlock; s < std::min(n, static_cast<std::size_t>(b + 1) * kBlock); ++s) {
      cv::integral(*samples[s], integral, CV_32S);
      for (std::size_t f = 0; f < features.size(); ++f) {
        codes[f * n + s] = static_cast<std::uint8_t>(LbpCode(integral, features[f], 0, 0));
      }
    }
  });
  return codes;
}

struct StumpChoice {
  double gain = -1.0;
  LbpStump stump;
};

// Gentle AdaBoost's weak learner on one categorical feature: the 256 codes ordered by their
// weighted mean response and cut where the weighted squared error is least.
StumpChoice BestStumpForFeature(int feature, const std::uint8_t* codes, const std::vector<int>& trimmed,
                                const std::vector<float>& signed_weights) {
  // Four interleaved histograms, so consecutive samples with the same code do not wait on each
  // other's store; signed weights (+w positive, -w negative) give the response sum directly.
  float weight[4][256] = {}, response[4][256] = {};
  const std::size_t count = trimmed.size();
  std::size_t k = 0;
  for (; k + 4 <= count; k += 4) {
    for (int lane = 0; lane < 4; ++lane) {
      const int s = trimmed[k + lane];
      const int c = codes[s];
      const float w = signed_weights[s];
      weight[lane][c] += std::abs(w);
      response[lane][c] += w;
    }
  }
  for (; k < count; ++k) {
    const int s = trimmed[k];
    weight[0][codes[s]] += std::abs(signed_weights[s]);
    response[0][codes[s]] += signed_weights[s];
  }
  double bin_weight[256], bin_response[256];
  std::pair<double, int> order[256];
  int used = 0;
  for (int c = 0; c < 256; ++c) {
    bin_weight[c] = double(weight[0][c]) + weight[1][c] + weight[2][c] + weight[3][c];
    bin_response[c] = double(response[0][c]) + response[1][c] + response[2][c] + response[3][c];
    if (bin_weight[c] > 0.0) order[used++] = {bin_response[c] / bin_weight[c], c};
  }
  std::sort(order, order + used);
  double total_weight = 0.0, total_response = 0.0;
  for (int j = 0; j < used; ++j) {
    total_weight += bin_weight[order[j].second];
    total_response += bin_response[order[j].second];
  }
  StumpChoice best;
  int best_cut = -1;
  double best_low_weight = 0, best_low_response = 0;
  double low_weight = 0.0, low_response = 0.0;
  for (int j = 0; j + 1 < used; ++j) {
    low_weight += bin_weight[order[j].second];
    low_response += bin_response[order[j].second];
    const double high_weight = total_weight - low_weight, high_response = total_response - low_response;
    if (low_weight <= 0.0 || high_weight <= 0.0) continue;
    const double gain = low_response * low_response / low_weight + high_response * high_response / high_weight;
    if (gain > best.gain) {
      best.gain = gain;
      best_cut = j;
      best_low_weight = low_weight;
      best_low_response = low_response;
    }
  }
  if (best_cut < 0) return best;
  best.stump.feature = feature;
  best.stump.left_codes.fill(0);
  for (int j = best_cut + 1; j < used; ++j) best.stump.left_codes[order[j].second >> 5] |= 1u << (order[j].second & 31);
  best.stump.left_value = static_cast<float>((total_response - best_low_response) / (total_weight - best_low_weight));
  best.stump.right_value = static_cast<float>(best_low_response / best_low_weight);
  return best;
}

struct StageOutcome {
  LbpStage stage;
  double hit_rate = 0.0, false_alarm = 1.0;
};

StageOutcome TrainStage(const std::vector<LbpFeature>& features, const std::vector<std::uint8_t>& codes, int positives,
                        int negatives, const CascadeTrainerOptions& options, const ParallelFor& parallel_for) {
  const int n = positives + negatives;
  std::vector<float> labels(n);
  std::vector<double> weights(n), sums(n, 0.0);
  for (int s = 0; s < n; ++s) {
    labels[s] = s < positives ? 1.0f : -1.0f;
    weights[s] = s < positives ? 0.5 / positives : 0.5 / negatives;
  }
  StageOutcome outcome;
  const int feature_count = static_cast<int>(features.size());
  constexpr int kFeatureBlock = 256;
  const int feature_blocks = (feature_count + kFeatureBlock - 1) / kFeatureBlock;
  std::vector<int> by_weight(n);
  while (static_cast<int>(outcome.stage.stumps.size()) < options.max_weak_per_stage) {
    // Weight trimming: the stump search looks only at the samples that carry the weight.
    std::iota(by_weight.begin(), by_weight.end(), 0);
    std::sort(by_weight.begin(), by_weight.end(), [&](int a, int b) { return weights[a] > weights[b]; });
    const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
    std::vector<int> trimmed;
    double kept = 0.0;
    for (int s : by_weight) {
      trimmed.push_back(s);
      kept += weights[s];
      if (kept >= options.weight_trim_rate * total && trimmed.size() >= 32) break;
    }
    std::sort(trimmed.begin(), trimmed.end());
    std::vector<float> signed_weights(n);
    for (int s = 0; s < n; ++s) signed_weights[s] = static_cast<float>(labels[s] * weights[s] * n);  // ~1 per sample
    std::vector<StumpChoice> block_best(feature_blocks);
    parallel_for(feature_blocks, [&](int b) {
      for (int f = b * kFeatureBlock; f < std::min(feature_count, (b + 1) * kFeatureBlock); ++f) {
        StumpChoice choice = BestStumpForFeature(f, &codes[static_cast<std::size_t>(f) * n], trimmed, signed_weights);
        if (choice.gain > block_best[b].gain) block_best[b] = choice;
      }
    });
    StumpChoice best;
    for (const StumpChoice& choice : block_best) {
      if (choice.gain > best.gain) best = choice;
    }
    if (best.gain < 0.0) break;  // every feature gives every sample one code: nothing left to learn
    const LbpStump& stump = best.stump;
    outcome.stage.stumps.push_back(stump);
    const std::uint8_t* feature_codes = &codes[static_cast<std::size_t>(stump.feature) * n];
    double weight_sum = 0.0;
    for (int s = 0; s < n; ++s) {
      const float value = stump.Value(feature_codes[s]);
      sums[s] += value;
      weights[s] *= std::exp(-static_cast<double>(labels[s]) * value);
      weight_sum += weights[s];
    }
    for (double& w : weights) w /= weight_sum;

    // The threshold that keeps min_hit_rate of the positives, as OpenCV will apply it.
    std::vector<double> positive_sums(sums.begin(), sums.begin() + positives);
    std::sort(positive_sums.begin(), positive_sums.end());
    const int index = std::clamp(static_cast<int>((1.0 - options.min_hit_rate) * positives), 0, positives - 1);
    const float threshold = static_cast<float>(positive_sums[index]);
    const double effective = EffectiveThreshold(threshold);
    int hits = 0, false_alarms = 0;
    for (int s = 0; s < n; ++s) {
      if (sums[s] >= effective) (s < positives ? hits : false_alarms) += 1;
    }
    outcome.stage.threshold = threshold;
    outcome.hit_rate = static_cast<double>(hits) / positives;
    outcome.false_alarm = static_cast<double>(false_alarms) / negatives;
    if (outcome.false_alarm <= options.max_false_alarm) break;
  }
  return outcome;
}

}  // namespace

StatusOr<TrainingResult> TrainLbpCascade(const std::vector<cv::Mat>& positives,
                                         const std::vector<cv::Mat>& hard_negatives,
                                         const std::vector<BackgroundImage>& backgrounds,
                                         const CascadeTrainerOptions& options, const ParallelFor& parallel_for,
                                         const std::function<void(const StageReport&)>& progress,
                                         const LbpCascade* gate) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const cv::Size window(options.window_width, options.window_height);
  for (std::size_t i = 0; i < positives.size(); ++i) {
    if (positives[i].type() != CV_8UC1 || positives[i].size() != window) {
      return Status::Error("positive sample " + std::to_string(i) + ": not an 8-bit grey image of the window's size");
    }
  }
  constexpr int kMinimumPositives = 20;
  if (static_cast<int>(positives.size()) < kMinimumPositives) {
    return Status::Error("only " + std::to_string(positives.size()) + " positive samples; at least " +
                         std::to_string(kMinimumPositives) + " are needed");
  }
  for (std::size_t i = 0; i < hard_negatives.size(); ++i) {
    if (hard_negatives[i].type() != CV_8UC1 || hard_negatives[i].size() != window) {
      return Status::Error("hard negative " + std::to_string(i) + ": not an 8-bit grey image of the window's size");
    }
  }
  std::vector<cv::Mat> hard_integrals(hard_negatives.size());
  for (std::size_t i = 0; i < hard_negatives.size(); ++i) cv::integral(hard_negatives[i], hard_integrals[i], CV_32S);
  for (const BackgroundImage& background : backgrounds) {
    if (background.grey.type() != CV_8UC1) return Status::Error(background.name + ": background is not an 8-bit grey image");
    if (gate != nullptr && (background.gate_pixels.type() != CV_8UC1 || background.gate_pixels.size() != background.grey.size())) {
      return Status::Error(background.name + ": no image in the first look's channel of the same size");
    }
  }
  if (gate != nullptr && gate->stages.empty()) return Status::Error("the first look has no stages");

  TrainingResult result;
  LbpCascade& cascade = result.cascade;
  cascade.window_width = options.window_width;
  cascade.window_height = options.window_height;
  cascade.features = AllLbpFeatures(options.window_width, options.window_height);
  cascade.training = {options.min_hit_rate, options.max_false_alarm, options.weight_trim_rate, options.max_weak_per_stage};

  const std::vector<PyramidLevel> levels =
      BuildPyramids(backgrounds, gate != nullptr ? gate->window_width : options.window_width,
                    gate != nullptr ? gate->window_height : options.window_height, options.pyramid_scale,
                    gate != nullptr, parallel_for);
  long long background_windows = 0;
  for (const PyramidLevel& level : levels) background_windows += level.windows;
  if (background_windows == 0) return Status::Error("no background image is as large as the window");

  std::vector<cv::Mat> positive_integrals(positives.size());
  parallel_for(static_cast<int>(positives.size()),
               [&](int i) { cv::integral(positives[i], positive_integrals[i], CV_32S); });

  for (int stage_index = 0; stage_index < options.stages; ++stage_index) {
    const auto started = std::chrono::steady_clock::now();
    std::vector<const cv::Mat*> samples;
    for (std::size_t i = 0; i < positives.size(); ++i) {
      if (EvaluateWindow(cascade, positive_integrals[i], 0, 0).accepted(cascade)) samples.push_back(&positives[i]);
    }
    const int positive_count = static_cast<int>(samples.size());
    if (positive_count < kMinimumPositives) {
      result.stop_reason = "the cascade keeps only " + std::to_string(positive_count) + " positives";
      break;
    }
    const int wanted_total = options.negatives_per_stage > 0 ? options.negatives_per_stage : positive_count;
    std::vector<const cv::Mat*> hard;
    for (std::size_t i = 0; i < hard_negatives.size() && static_cast<int>(hard.size()) < wanted_total / 2; ++i) {
      if (EvaluateWindow(cascade, hard_integrals[i], 0, 0).accepted(cascade)) hard.push_back(&hard_negatives[i]);
    }
    const int wanted = wanted_total - static_cast<int>(hard.size());
    MiningOutcome mined = MineNegatives(cascade, gate, levels, wanted, options.max_windows_tried_per_stage,
                                        options.seed + 7919ull * static_cast<std::uint64_t>(stage_index), parallel_for);
    const double acceptance = mined.tried > 0 ? static_cast<double>(mined.accepted) / mined.tried : 0.0;
    if (static_cast<int>(mined.windows.size()) < std::max(10, wanted / 2)) {
      result.stop_reason = "the backgrounds hold no more false alarms: " + std::to_string(mined.windows.size()) +
                           " found in " + std::to_string(mined.tried) + " windows (acceptance " +
                           std::to_string(acceptance) + ")";
      break;
    }
    for (const cv::Mat& window_image : mined.windows) samples.push_back(&window_image);
    samples.insert(samples.end(), hard.begin(), hard.end());
    const int negative_count = static_cast<int>(mined.windows.size() + hard.size());
    const std::vector<std::uint8_t> codes = CodeTable(cascade.features, samples, parallel_for);
    StageOutcome stage = TrainStage(cascade.features, codes, positive_count, negative_count, options, parallel_for);
    if (stage.stage.stumps.empty()) {
      result.stop_reason = "no feature separates the positives from the negatives any more";
      break;
    }
    cascade.stages.push_back(std::move(stage.stage));
    StageReport report;
    report.stage = stage_index;
    report.positives = positive_count;
    report.negatives = negative_count;
    report.weak_count = static_cast<int>(cascade.stages.back().stumps.size());
    report.hit_rate = stage.hit_rate;
    report.false_alarm = stage.false_alarm;
    report.acceptance_before = acceptance;
    report.windows_tried = mined.tried;
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    result.stages.push_back(report);
    if (progress) progress(report);
  }
  if (cascade.stages.empty()) return Status::Error("no stage could be trained: " + result.stop_reason);
  if (result.stop_reason.empty()) result.stop_reason = "all " + std::to_string(options.stages) + " stages trained";
  return result;
}

}  // namespace richmap
