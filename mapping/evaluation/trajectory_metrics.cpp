#include "mapping/evaluation/trajectory_metrics.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

namespace richmap {
namespace {

// Splits a line into numbers; nullopt if a token is not a finite number.
std::optional<std::vector<double>> Numbers(std::string_view line) {
  std::vector<double> values;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ',')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != ',') ++i;
    if (i == start) break;
    double v = 0;
    const auto r = std::from_chars(line.data() + start, line.data() + i, v);
    if (r.ec != std::errc() || r.ptr != line.data() + i || !std::isfinite(v)) return std::nullopt;
    values.push_back(v);
  }
  return values;
}

template <typename Fn>
Status ForEachLine(std::string_view text, const std::string& source, Fn&& fn) {
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    ++number;
    pos = end + 1;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') {
      if (end == text.size()) break;
      continue;
    }
    const auto values = Numbers(line);
    const std::string where = source + ":" + std::to_string(number) + ": ";
    if (!values) return Status::Error(where + "a field is not a finite number");
    if (Status s = fn(*values); !s.ok()) return s.WithContext(where);
    if (end == text.size()) break;
  }
  return Status::Ok();
}

ErrorStatistics Statistics(const std::vector<double>& errors) {
  ErrorStatistics s;
  if (errors.empty()) return s;
  double sum = 0;
  for (double e : errors) {
    sum += e;
    s.max = std::max(s.max, e);
  }
  s.mean = sum / errors.size();
  double var = 0;
  for (double e : errors) var += (e - s.mean) * (e - s.mean);
  // Sample standard deviation (n - 1), as the published figures use.
  s.stddev = errors.size() > 1 ? std::sqrt(var / (errors.size() - 1)) : 0.0;
  return s;
}

// Index of the pose nearest in time, or -1 if none within max_dt.
int Nearest(const std::vector<StampedPose>& sorted, double stamp, double max_dt) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), stamp,
                             [](const StampedPose& p, double t) { return p.stamp_seconds < t; });
  int best = -1;
  double best_dt = max_dt;
  for (auto c : {it, it == sorted.begin() ? it : it - 1}) {
    if (c == sorted.end()) continue;
    const double dt = std::abs(c->stamp_seconds - stamp);
    if (dt <= best_dt) {
      best_dt = dt;
      best = static_cast<int>(c - sorted.begin());
    }
  }
  return best;
}

// Sorts by stamp and keeps, of poses sharing a stamp, the first in file order: logs repeat
// stamps (and mis-stamp a few lines), and a later duplicate must not win by accident.
void SortByStamp(std::vector<StampedPose>* poses) {
  std::stable_sort(poses->begin(), poses->end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.stamp_seconds < b.stamp_seconds; });
  poses->erase(std::unique(poses->begin(), poses->end(),
                           [](const StampedPose& a, const StampedPose& b) { return a.stamp_seconds == b.stamp_seconds; }),
               poses->end());
}

}  // namespace

StatusOr<std::vector<StampedPose>> ParseTrajectory(std::string_view text, const std::string& source) {
  std::vector<StampedPose> poses;
  Status s = ForEachLine(text, source, [&](const std::vector<double>& v) {
    if (v.size() != 4) return Status::Error("expected 4 numbers (t x y theta), got " + std::to_string(v.size()));
    poses.push_back({v[0], Rigid2{v[1], v[2], NormalizeAngleRadians(v[3])}});
    return Status::Ok();
  });
  if (!s.ok()) return s;
  if (poses.empty()) return Status::Error(source + ": no poses");
  return poses;
}

StampDefects FindStampDefects(const std::vector<StampedPose>& poses) {
  StampDefects defects;
  std::vector<const StampedPose*> by_stamp;
  by_stamp.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    by_stamp.push_back(&poses[i]);
    if (i > 0 && poses[i].stamp_seconds < poses[i - 1].stamp_seconds) {
      if (defects.earlier_than_previous++ == 0) defects.first_earlier_index = static_cast<int>(i);
    }
  }
  std::stable_sort(by_stamp.begin(), by_stamp.end(),
                   [](const StampedPose* a, const StampedPose* b) { return a->stamp_seconds < b->stamp_seconds; });
  const StampedPose* group_first = nullptr;
  for (const StampedPose* p : by_stamp) {
    if (group_first != nullptr && p->stamp_seconds == group_first->stamp_seconds) {
      ++defects.repeated_stamps;
      const Rigid2& a = group_first->pose;
      const Rigid2& b = p->pose;
      if (a.x_meters != b.x_meters || a.y_meters != b.y_meters || a.theta_radians != b.theta_radians) {
        ++defects.repeated_with_other_pose;
      }
    } else {
      group_first = p;
    }
  }
  return defects;
}

StatusOr<std::vector<Relation>> ParseRelations(std::string_view text, const std::string& source) {
  std::vector<Relation> relations;
  Status s = ForEachLine(text, source, [&](const std::vector<double>& v) {
    if (v.size() != 8) {
      return Status::Error("expected 8 numbers (t1 t2 x y z roll pitch yaw), got " + std::to_string(v.size()));
    }
    relations.push_back({v[0], v[1], Rigid2{v[2], v[3], NormalizeAngleRadians(v[7])}});
    return Status::Ok();
  });
  if (!s.ok()) return s;
  if (relations.empty()) return Status::Error(source + ": no relations");
  return relations;
}

RelationResult EvaluateRelations(std::vector<StampedPose> trajectory, const std::vector<Relation>& relations,
                                 double max_dt_seconds) {
  SortByStamp(&trajectory);
  RelationResult result;
  std::vector<double> translation, rotation;
  for (const Relation& r : relations) {
    const int a = Nearest(trajectory, r.first_stamp_seconds, max_dt_seconds);
    const int b = Nearest(trajectory, r.second_stamp_seconds, max_dt_seconds);
    if (a < 0 || b < 0) {
      ++result.skipped;
      continue;
    }
    const Rigid2 estimated = trajectory[a].pose.inverse() * trajectory[b].pose;
    const Rigid2 error = r.motion.inverse() * estimated;
    translation.push_back(std::hypot(error.x_meters, error.y_meters));
    rotation.push_back(std::abs(RadiansToDegrees(error.theta_radians)));
    ++result.used;
  }
  result.translation_meters = Statistics(translation);
  result.rotation_degrees = Statistics(rotation);
  return result;
}

AbsoluteResult EvaluateAbsolute(const std::vector<StampedPose>& estimate, std::vector<StampedPose> truth,
                                double max_dt_seconds) {
  SortByStamp(&truth);
  std::vector<std::pair<const StampedPose*, const StampedPose*>> pairs;
  for (const StampedPose& e : estimate) {
    const int t = Nearest(truth, e.stamp_seconds, max_dt_seconds);
    if (t >= 0) pairs.emplace_back(&e, &truth[t]);
  }
  AbsoluteResult result;
  result.matched = static_cast<int>(pairs.size());
  if (pairs.empty()) return result;
  // Closed-form 2-D rigid alignment (Umeyama without scale).
  Eigen::Vector2d mean_e = Eigen::Vector2d::Zero(), mean_t = Eigen::Vector2d::Zero();
  for (const auto& [e, t] : pairs) {
    mean_e += e->pose.translation();
    mean_t += t->pose.translation();
  }
  mean_e /= pairs.size();
  mean_t /= pairs.size();
  double sxx = 0, sxy = 0;
  for (const auto& [e, t] : pairs) {
    const Eigen::Vector2d a = e->pose.translation() - mean_e, b = t->pose.translation() - mean_t;
    sxx += a.dot(b);
    sxy += a.x() * b.y() - a.y() * b.x();
  }
  const double angle = std::atan2(sxy, sxx);
  const Eigen::Rotation2Dd rotation(angle);
  const Eigen::Vector2d offset = mean_t - rotation * mean_e;
  result.truth_from_estimate = Rigid2{offset.x(), offset.y(), angle};
  std::vector<double> translation, rotation_errors;
  double sum2 = 0;
  for (const auto& [e, t] : pairs) {
    const Rigid2 aligned = result.truth_from_estimate * e->pose;
    const double d = (aligned.translation() - t->pose.translation()).norm();
    translation.push_back(d);
    sum2 += d * d;
    rotation_errors.push_back(std::abs(RadiansToDegrees(NormalizeAngleRadians(aligned.theta_radians - t->pose.theta_radians))));
  }
  result.rmse_meters = std::sqrt(sum2 / pairs.size());
  result.translation_meters = Statistics(translation);
  result.rotation_degrees = Statistics(rotation_errors);
  return result;
}

}  // namespace richmap
