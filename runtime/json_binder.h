#pragma once
// JsonBinder: copies the fields of a JSON options file into typed members, rejecting unknown
// keys and wrong types with the key's path in the error ("simulator.laser.rate_hz: expected a
// number"). A missing key leaves its member at its default. One binder for every options file
// (the simulator's, SLAM's), so they all report the same way.

#include <set>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "mapping/common/status.h"

namespace richmap {

class JsonBinder {
 public:
  JsonBinder(const nlohmann::json& object, std::string path, Status* status)
      : object_(object), path_(std::move(path)), status_(status) {
    if (!object_.is_object()) Fail("expected an object");
  }
  // Unknown keys are reported when the binder goes: every Bind() has named its key by then.
  ~JsonBinder() {
    if (!status_->ok() || !object_.is_object()) return;
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      if (!known_.count(it.key())) {
        *status_ = Status::Error(path_ + "." + it.key() + ": unknown key");
        return;
      }
    }
  }
  JsonBinder(const JsonBinder&) = delete;
  JsonBinder& operator=(const JsonBinder&) = delete;

  template <typename T>
  void Bind(const char* key, T* value) {
    known_.insert(key);
    if (!status_->ok() || !object_.is_object()) return;
    auto it = object_.find(key);
    if (it == object_.end()) return;
    if constexpr (std::is_same_v<T, bool>) {
      if (!it->is_boolean()) return Fail(std::string(key) + ": expected true or false");
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!it->is_string()) return Fail(std::string(key) + ": expected a string");
    } else if constexpr (std::is_integral_v<T>) {
      if (!it->is_number_integer()) return Fail(std::string(key) + ": expected an integer");
      if constexpr (std::is_unsigned_v<T>) {
        if (it->is_number_integer() && !it->is_number_unsigned()) return Fail(std::string(key) + ": expected an integer >= 0");
      }
    } else {
      if (!it->is_number()) return Fail(std::string(key) + ": expected a number");
    }
    *value = it->get<T>();
  }
  bool Has(const char* key) const { return object_.is_object() && object_.contains(key); }
  // The binder of a nested object (an empty one when the key is missing).
  JsonBinder Child(const char* key) {
    known_.insert(key);
    static const nlohmann::json kEmpty = nlohmann::json::object();
    if (Has(key)) return JsonBinder(object_[key], path_ + "." + key, status_);
    return JsonBinder(kEmpty, path_ + "." + key, status_);
  }

 private:
  // Child() returns by value (guaranteed elision); nothing else copies a binder.
  void Fail(const std::string& what) {
    if (status_->ok()) *status_ = Status::Error(path_ + ": " + what);
  }
  const nlohmann::json& object_;
  std::string path_;
  Status* status_;
  std::set<std::string> known_;
};

}  // namespace richmap
