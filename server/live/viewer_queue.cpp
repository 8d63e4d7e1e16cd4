#include "server/live/viewer_queue.h"

namespace richmap::server {

Message MakeText(const std::string& text) {
  return std::make_shared<const std::vector<std::uint8_t>>(text.begin(), text.end());
}

bool ViewerQueue::PushControl(Message text) {
  const bool full = control_.size() == kMaxControl;
  if (full) {
    control_.pop_front();
    ++dropped_;
  }
  control_.push_back(std::move(text));
  return !full;
}

void ViewerQueue::SetPose(Message text) {
  if (pose_) ++dropped_;
  pose_ = std::move(text);
}

void ViewerQueue::SetVideo(int feed, Message frame) {
  if (feed < 0 || feed >= kFeeds) return;
  if (video_[feed]) ++dropped_;
  video_[feed] = std::move(frame);
}

void ViewerQueue::MarkTiles(const std::vector<TileKey>& keys) { dirty_.insert(keys.begin(), keys.end()); }

void ViewerQueue::Resync(const std::vector<TileKey>& all_keys) {
  control_.clear();
  have_.clear();
  dirty_.clear();
  dirty_.insert(all_keys.begin(), all_keys.end());
  control_.push_back(MakeText(R"({"type":"resync"})"));
  behind_bytes_ = 0;
  ++resyncs_;
}

std::optional<Outgoing> ViewerQueue::Next(TileTable& tiles) {
  Outgoing out;
  if (!control_.empty()) {
    out.bytes = std::move(control_.front());
    control_.pop_front();
  } else if (pose_) {
    out.bytes = std::move(pose_);
    pose_.reset();
  } else {
    for (auto& frame : video_) {
      if (frame) {
        out.binary = true;
        out.bytes = std::move(frame);
        frame.reset();
        break;
      }
    }
    if (!out.bytes) {
      while (!dirty_.empty() && !out.bytes) {
        const TileKey key = *dirty_.begin();
        dirty_.erase(dirty_.begin());
        const std::uint32_t current = tiles.Version(key);
        auto have = have_.find(key);
        if (current == 0 || (have != have_.end() && have->second == current)) continue;
        out.binary = true;
        out.bytes = tiles.MessageFor(key, have == have_.end() ? 0 : have->second);
        have_[key] = current;
      }
    }
  }
  if (!out.bytes) return std::nullopt;
  behind_bytes_ += out.bytes->size();
  return out;
}

}  // namespace richmap::server
