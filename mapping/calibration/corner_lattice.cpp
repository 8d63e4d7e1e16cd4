#include "mapping/calibration/corner_lattice.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <map>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace richmap::calibration {
namespace {

struct Saddle {
  cv::Point2f pixel;
  float response = 0.0f;
};

float Sample(const cv::Mat& smooth, cv::Point2f p) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  if (x < 0 || y < 0 || x + 1 >= smooth.cols || y + 1 >= smooth.rows) return -1.0f;
  const float fx = p.x - x, fy = p.y - y;
  const float* r0 = smooth.ptr<float>(y);
  const float* r1 = smooth.ptr<float>(y + 1);
  return (1 - fy) * ((1 - fx) * r0[x] + fx * r0[x + 1]) + fy * ((1 - fx) * r1[x] + fx * r1[x + 1]);
}

bool LooksLikeXCorner(const cv::Mat& smooth, cv::Point2f p) {
  constexpr int kSamples = 16;
  constexpr float kRadius = 5.0f;
  std::complex<float> first(0.0f, 0.0f), second(0.0f, 0.0f);
  for (int k = 0; k < kSamples; ++k) {
    const float angle = 2.0f * static_cast<float>(M_PI) * k / kSamples;
    const float value = Sample(smooth, p + kRadius * cv::Point2f(std::cos(angle), std::sin(angle)));
    if (value < 0.0f) return false;
    first += value * std::polar(1.0f, -angle);
    second += value * std::polar(1.0f, -2.0f * angle);
  }
  const float a1 = 2.0f * std::abs(first) / kSamples, a2 = 2.0f * std::abs(second) / kSamples;
  return a2 > 4.0f && a2 > 1.5f * a1;
}

// Strongest saddle points first. The blur keeps sensor noise from making saddles of its own
// and is well below the smallest square the detectors can use (about 10 px).
std::vector<Saddle> FindSaddles(const cv::Mat& grey, const cv::Mat& smooth) {
  cv::Mat dxx, dyy, dxy;
  cv::Sobel(smooth, dxx, CV_32F, 2, 0, 3);
  cv::Sobel(smooth, dyy, CV_32F, 0, 2, 3);
  cv::Sobel(smooth, dxy, CV_32F, 1, 1, 3);
  const cv::Mat response = dxy.mul(dxy) - dxx.mul(dyy);  // -det(Hessian)
  cv::Mat peaks;
  cv::dilate(response, peaks, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  double strongest = 0.0;
  cv::minMaxLoc(response, nullptr, &strongest);
  const float floor = static_cast<float>(0.01 * strongest);
  std::vector<Saddle> saddles;
  constexpr int kBorder = 6;
  for (int y = kBorder; y < response.rows - kBorder; ++y) {
    const float* r = response.ptr<float>(y);
    const float* m = peaks.ptr<float>(y);
    for (int x = kBorder; x < response.cols - kBorder; ++x) {
      if (r[x] > floor && r[x] >= m[x]) saddles.push_back({cv::Point2f(static_cast<float>(x), static_cast<float>(y)), r[x]});
    }
  }
  std::sort(saddles.begin(), saddles.end(), [](const Saddle& a, const Saddle& b) { return a.response > b.response; });
  // Sensor noise makes saddles everywhere; an X corner is the one whose ring around it goes
  // bright, dark, bright, dark with opposite sides alike (a strong second harmonic, a weak
  // first).
  std::vector<Saddle> x_corners;
  for (const Saddle& s : saddles) {
    if (LooksLikeXCorner(smooth, s.pixel)) x_corners.push_back(s);
    if (x_corners.size() >= 800) break;
  }
  saddles = std::move(x_corners);
  if (saddles.empty()) return saddles;
  std::vector<cv::Point2f> points;
  for (const Saddle& s : saddles) points.push_back(s.pixel);
  cv::cornerSubPix(grey, points, cv::Size(3, 3), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
  for (std::size_t i = 0; i < saddles.size(); ++i) saddles[i].pixel = points[i];
  return saddles;
}

// +1 or -1 for the two kinds of X corner in the lattice frame (u, v): which diagonal is the
// bright one. 0 when the point is no X corner: an edge's end or a square's outer corner has
// one quadrant unlike its opposite.
int CornerType(const cv::Mat& smooth, cv::Point2f p, cv::Point2f u, cv::Point2f v) {
  const cv::Point2f a = 0.3f * (u + v), b = 0.3f * (u - v);
  const float pa = Sample(smooth, p + a), na = Sample(smooth, p - a), pb = Sample(smooth, p + b), nb = Sample(smooth, p - b);
  if (pa < 0 || na < 0 || pb < 0 || nb < 0) return 0;
  const float d = (pa + na) - (pb + nb);
  if (std::abs(d) < 20.0f) return 0;  // 10 grey levels between the squares at the least
  if (std::abs(pa - na) > 0.35f * std::abs(d) || std::abs(pb - nb) > 0.35f * std::abs(d)) return 0;
  return d > 0 ? 1 : -1;
}

struct Node {
  int saddle;
  cv::Point2f u, v;  // the lattice's steps here, along its columns and rows
  int type;
};

float Length(cv::Point2f p) { return std::hypot(p.x, p.y); }

class Grower {
 public:
  Grower(const std::vector<Saddle>& saddles, const cv::Mat& smooth, int max_extent)
      : saddles_(saddles), smooth_(smooth), max_extent_(max_extent), used_(saddles.size(), false) {}

  // The lattice grown from seed `s`, or nothing when `s` has no X-corner neighbours.
  std::map<std::pair<int, int>, Node> Grow(int s) {
    std::map<std::pair<int, int>, Node> lattice;
    std::fill(used_.begin(), used_.end(), false);
    // The seed's steps: its nearest saddle, and the nearest one roughly square to that.
    const cv::Point2f p = saddles_[s].pixel;
    int first = -1;
    float first_d = 1e9f;
    for (int i = 0; i < static_cast<int>(saddles_.size()); ++i) {
      const float d = Length(saddles_[i].pixel - p);
      if (i != s && d > 4.0f && d < first_d) first_d = d, first = i;
    }
    if (first < 0) return lattice;
    const cv::Point2f u = saddles_[first].pixel - p;
    int second = -1;
    float second_d = 1e9f;
    for (int i = 0; i < static_cast<int>(saddles_.size()); ++i) {
      if (i == s || i == first) continue;
      const cv::Point2f w = saddles_[i].pixel - p;
      const float d = Length(w);
      const float cosine = std::abs(w.dot(u)) / (d * first_d);
      if (d > 0.6f * first_d && d < 1.7f * first_d && cosine < 0.5f && d < second_d) second_d = d, second = i;
    }
    if (second < 0) return lattice;
    const cv::Point2f v = saddles_[second].pixel - p;
    const int type = CornerType(smooth_, p, u, v);
    if (type == 0 || CornerType(smooth_, saddles_[first].pixel, u, v) != -type ||
        CornerType(smooth_, saddles_[second].pixel, u, v) != -type) {
      return lattice;
    }
    lattice[{0, 0}] = Node{s, u, v, type};
    used_[static_cast<std::size_t>(s)] = true;
    std::deque<std::pair<int, int>> open{{0, 0}};
    int min_i = 0, max_i = 0, min_j = 0, max_j = 0;
    while (!open.empty()) {
      const auto [i, j] = open.front();
      open.pop_front();
      const Node node = lattice.at({i, j});
      const cv::Point2f here = saddles_[static_cast<std::size_t>(node.saddle)].pixel;
      for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const std::pair<int, int> next{i + di, j + dj};
        if (lattice.count(next)) continue;
        const int ni = next.first, nj = next.second;
        if (std::max(max_i, ni) - std::min(min_i, ni) + 1 > max_extent_ || std::max(max_j, nj) - std::min(min_j, nj) + 1 > max_extent_) continue;
        // The next corner continues the line through the last two; at a lattice's edge, the
        // local steps.
        cv::Point2f step = static_cast<float>(di) * node.u + static_cast<float>(dj) * node.v;
        const auto behind = lattice.find({i - di, j - dj});
        if (behind != lattice.end()) step = here - saddles_[static_cast<std::size_t>(behind->second.saddle)].pixel;
        const cv::Point2f predicted = here + step;
        const float tolerance = 0.3f * Length(step);
        int best = -1;
        float best_d = tolerance;
        for (int k = 0; k < static_cast<int>(saddles_.size()); ++k) {
          if (used_[static_cast<std::size_t>(k)]) continue;
          const float d = Length(saddles_[static_cast<std::size_t>(k)].pixel - predicted);
          if (d < best_d) best_d = d, best = k;
        }
        if (best < 0) continue;
        const cv::Point2f there = saddles_[static_cast<std::size_t>(best)].pixel;
        const cv::Point2f taken = there - here;
        const float ratio = Length(taken) / std::max(1e-3f, Length(step));
        if (ratio < 0.7f || ratio > 1.4f) continue;
        Node added{best, node.u, node.v, -node.type};
        if (di != 0) added.u = static_cast<float>(di) * taken;
        if (dj != 0) added.v = static_cast<float>(dj) * taken;
        if (CornerType(smooth_, there, added.u, added.v) != added.type) continue;
        lattice[next] = added;
        used_[static_cast<std::size_t>(best)] = true;
        min_i = std::min(min_i, ni), max_i = std::max(max_i, ni);
        min_j = std::min(min_j, nj), max_j = std::max(max_j, nj);
        open.push_back(next);
      }
    }
    return lattice;
  }

  // Fills the corners growth stepped past (a noisy corner, a turn at the lattice's edge, the
  // far side of a marker): each missing index within one step of the lattice, and inside the
  // board, is predicted by a homography of the lattice's nearby corners (local, so a lens's
  // distortion does not matter) and takes the nearest X corner of the right type there.
  void Complete(std::map<std::pair<int, int>, Node>* lattice, int max_columns, int max_rows) {
    for (int round = 0; round < 3; ++round) {
      int min_i = 1 << 20, max_i = -(1 << 20), min_j = 1 << 20, max_j = -(1 << 20);
      for (const auto& [index, node] : *lattice) {
        min_i = std::min(min_i, index.first), max_i = std::max(max_i, index.first);
        min_j = std::min(min_j, index.second), max_j = std::max(max_j, index.second);
      }
      const int type_at_origin = lattice->begin()->second.type * (((lattice->begin()->first.first + lattice->begin()->first.second) % 2 == 0) ? 1 : -1);
      int added = 0;
      for (int i = min_i - 1; i <= max_i + 1; ++i) {
        for (int j = min_j - 1; j <= max_j + 1; ++j) {
          if (lattice->count({i, j})) continue;
          const int columns = std::max(max_i, i) - std::min(min_i, i) + 1, rows = std::max(max_j, j) - std::min(min_j, j) + 1;
          if (!((columns <= max_columns && rows <= max_rows) || (columns <= max_rows && rows <= max_columns))) continue;
          std::vector<cv::Point2f> from, to;
          for (const auto& [index, node] : *lattice) {
            if (std::abs(index.first - i) <= 3 && std::abs(index.second - j) <= 3) {
              from.emplace_back(static_cast<float>(index.first), static_cast<float>(index.second));
              to.push_back(saddles_[static_cast<std::size_t>(node.saddle)].pixel);
            }
          }
          if (from.size() < 6) continue;
          const cv::Mat h = cv::findHomography(from, to, 0);
          if (h.empty()) continue;
          std::vector<cv::Point2f> at;
          const float fi = static_cast<float>(i), fj = static_cast<float>(j);
          cv::perspectiveTransform(std::vector<cv::Point2f>{{fi, fj}, {fi + 1, fj}, {fi, fj + 1}}, at, h);
          const cv::Point2f u = at[1] - at[0], v = at[2] - at[0];
          const float tolerance = 0.25f * std::min(Length(u), Length(v));
          int best = -1;
          float best_d = tolerance;
          for (int k = 0; k < static_cast<int>(saddles_.size()); ++k) {
            if (used_[static_cast<std::size_t>(k)]) continue;
            const float d = Length(saddles_[static_cast<std::size_t>(k)].pixel - at[0]);
            if (d < best_d) best_d = d, best = k;
          }
          if (best < 0) continue;
          const int type = type_at_origin * (((i + j) % 2 == 0) ? 1 : -1);
          if (CornerType(smooth_, saddles_[static_cast<std::size_t>(best)].pixel, u, v) != type) continue;
          (*lattice)[{i, j}] = Node{best, u, v, type};
          used_[static_cast<std::size_t>(best)] = true;
          min_i = std::min(min_i, i), max_i = std::max(max_i, i);
          min_j = std::min(min_j, j), max_j = std::max(max_j, j);
          ++added;
        }
      }
      if (added == 0) return;
    }
  }

 private:
  const std::vector<Saddle>& saddles_;
  const cv::Mat& smooth_;
  const int max_extent_;
  std::vector<bool> used_;
};

}  // namespace

CornerLattice FindCornerLattice(const cv::Mat& grey, int max_columns, int max_rows, int min_corners) {
  CornerLattice best;
  if (grey.empty() || grey.type() != CV_8UC1 || max_columns < 2 || max_rows < 2) return best;
  cv::Mat smooth;
  grey.convertTo(smooth, CV_32F);
  cv::GaussianBlur(smooth, smooth, cv::Size(0, 0), 2.0);
  const std::vector<Saddle> saddles = FindSaddles(grey, smooth);
  Grower grower(saddles, smooth, std::max(max_columns, max_rows));
  const int seeds = std::min<int>(40, static_cast<int>(saddles.size()));
  for (int s = 0; s < seeds; ++s) {
    std::map<std::pair<int, int>, Node> lattice = grower.Grow(s);
    if (lattice.size() < 8) continue;
    grower.Complete(&lattice, max_columns, max_rows);
    if (static_cast<int>(lattice.size()) < std::max(min_corners, static_cast<int>(best.pixels.size()) + 1)) continue;
    int min_i = 1 << 20, max_i = -(1 << 20), min_j = 1 << 20, max_j = -(1 << 20);
    for (const auto& [index, node] : lattice) {
      min_i = std::min(min_i, index.first), max_i = std::max(max_i, index.first);
      min_j = std::min(min_j, index.second), max_j = std::max(max_j, index.second);
    }
    const int columns = max_i - min_i + 1, rows = max_j - min_j + 1;
    const bool fits = (columns <= max_columns && rows <= max_rows) || (columns <= max_rows && rows <= max_columns);
    if (!fits || columns < 3 || rows < 3) continue;
    CornerLattice found;
    found.columns = columns;
    found.rows = rows;
    for (const auto& [index, node] : lattice) {
      found.pixels.push_back(saddles[static_cast<std::size_t>(node.saddle)].pixel);
      found.indices.emplace_back(index.first - min_i, index.second - min_j);
    }
    best = std::move(found);
  }
  if (best.pixels.empty()) return best;
  // The saddles were placed on a window for the smallest squares; the corners are refined on
  // one half the lattice's step wide, as wide as the squares allow without reaching the next
  // corner's edges (MRT's thermal set: RMS 0.75 px at a fifth of the step, 0.42 at a half,
  // 0.69 at four fifths).
  std::vector<float> steps;
  for (std::size_t a = 0; a < best.indices.size(); ++a) {
    for (std::size_t b = a + 1; b < best.indices.size(); ++b) {
      const cv::Point2i d = best.indices[b] - best.indices[a];
      if (std::abs(d.x) + std::abs(d.y) == 1) steps.push_back(Length(best.pixels[b] - best.pixels[a]));
    }
  }
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const int window = std::clamp(static_cast<int>(0.25f * steps[steps.size() / 2]), 3, 16);
  // A corner whose window would leave the image is placed from half a window and pulled
  // inwards; a board cut by the image's edge loses those (on the simulator's scene they made
  // the partial views' RMS two to four times the whole ones').
  const int margin = window + 2;
  CornerLattice inside;
  inside.columns = best.columns;
  inside.rows = best.rows;
  for (std::size_t i = 0; i < best.pixels.size(); ++i) {
    const cv::Point2f& p = best.pixels[i];
    if (p.x < margin || p.y < margin || p.x > grey.cols - 1 - margin || p.y > grey.rows - 1 - margin) continue;
    inside.pixels.push_back(p);
    inside.indices.push_back(best.indices[i]);
  }
  if (static_cast<int>(inside.pixels.size()) < min_corners) return CornerLattice{};
  cv::cornerSubPix(grey, inside.pixels, cv::Size(window, window), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.01));
  return inside;
}

}  // namespace richmap::calibration
