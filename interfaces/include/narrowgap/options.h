// Options handed to a plugin's factory: the `options:` map of a stack entry in
// the study file, as scalar strings with typed accessors.
//
// A plugin reads every option it knows through get() (or getInRange(),
// getChoice()), then calls rejectUnknown() (docs/plugins.md, "The plugin
// template", shows the one table of keys, fields and ranges that serves both
// the reading and the Options struct's validate()): every key read is recorded, in the
// order read, so the keys a plugin accepts are written once, where they are
// read, and listed from there when a study names one it does not. Any problem
// throws OptionsError naming the key, what was
// expected and what was given; the host adds the study file and line (kept in
// `where`, a SourceLocation) and reports it as bad input (exit status 2).
#pragma once

#include <algorithm>
#include <charconv>
#include <map>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

#include "narrowgap/source_location.h"

namespace narrowgap {

class OptionsError : public std::runtime_error {
 public:
  OptionsError(std::string key, SourceLocation where, const std::string& message)
      : std::runtime_error(message), key_(std::move(key)), where_(std::move(where)) {}
  const std::string& key() const { return key_; }
  // Where the offending key was written; empty when it was not in a file.
  const SourceLocation& location() const { return where_; }
  // The same as printed, "file:line".
  std::string where() const { return where_.str(); }

 private:
  std::string key_;
  SourceLocation where_;
};

class PluginOptions {
 public:
  struct Value {
    std::string text;      // the scalar as written
    SourceLocation where;  // where it was written, or empty
  };

  void set(const std::string& key, std::string text, SourceLocation where = {}) {
    values_[key] = Value{std::move(text), std::move(where)};
  }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::map<std::string, Value>& values() const { return values_; }

  // Typed read with a default. T is one of double, int, bool, std::string.
  template <typename T>
  T get(const std::string& key, const T& fallback) const {
    const auto it = values_.find(key);
    if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.push_back(key);
    if (it == values_.end()) return fallback;
    return parse<T>(key, it->second);
  }

  // A read whose value must lie in [lo, hi].
  template <typename T>
  T getInRange(const std::string& key, const T& fallback, const T& lo, const T& hi) const {
    const T v = get<T>(key, fallback);
    if (v < lo || v > hi) fail(key, rangeMessage(lo, hi, values_.at(key).text));
    return v;
  }

  // "expected a value in [lo, hi], got <got>": getInRange's words, for
  // checkOptionRange too.
  template <typename T>
  static std::string rangeMessage(const T& lo, const T& hi, const std::string& got) {
    return "expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + got;
  }

  // A read whose value must be one of `choices`.
  std::string getChoice(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& choices) const {
    const std::string v = get<std::string>(key, fallback);
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      fail(key, "expected one of " + list + ", got " + v);
    }
    return v;
  }

  // Throws for the first key that no get() asked for, listing the keys read.
  void rejectUnknown() const { rejectUnread(asked_); }

  // The same, listing `known` in the message instead (plugins written before
  // the reads were recorded).
  void rejectUnknown(const std::vector<std::string>& known) const { rejectUnread(known); }

  // The visitor that reads a plugin's table of ranged options (docs/plugins.md,
  // "The plugin template"): each (key, field, lo, hi) into its field, with
  // getInRange.
  auto rangedReader() const {
    return [this](const std::string& key, auto& field, auto lo, auto hi) {
      using T = std::decay_t<decltype(field)>;
      field = getInRange<T>(key, field, static_cast<T>(lo), static_cast<T>(hi));
    };
  }

  // Runs `check` (an Options struct's validate()) and gives an OptionsError
  // it throws without a place the place where its key was written.
  template <typename Check>
  void checkAt(Check&& check) const {
    try {
      check();
    } catch (const OptionsError& e) {
      const auto it = values_.find(e.key());
      if (!e.location().empty() || it == values_.end()) throw;
      throw OptionsError(e.key(), it->second.where, e.what());
    }
  }

  // The keys get() was asked for so far, in the order first asked.
  const std::vector<std::string>& keysRead() const { return asked_; }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    const auto it = values_.find(key);
    throw OptionsError(key, it == values_.end() ? SourceLocation{} : it->second.where, key + ": " + message);
  }

 private:
  void rejectUnread(const std::vector<std::string>& listed) const {
    for (const auto& [key, value] : values_) {
      if (std::find(asked_.begin(), asked_.end(), key) != asked_.end()) continue;
      std::string list;
      for (const auto& k : listed) list += (list.empty() ? "" : ", ") + k;
      fail(key, "unknown option; expected one of: " + (list.empty() ? std::string("(none)") : list));
    }
  }

  template <typename T>
  T parse(const std::string& key, const Value& v) const {
    if constexpr (std::is_same_v<T, std::string>) {
      return v.text;
    } else if constexpr (std::is_same_v<T, bool>) {
      if (v.text == "true" || v.text == "yes" || v.text == "on") return true;
      if (v.text == "false" || v.text == "no" || v.text == "off") return false;
      fail(key, "expected true or false, got " + v.text);
    } else {
      T out{};
      const char* first = v.text.data();
      const char* last = first + v.text.size();
      const auto [ptr, ec] = std::from_chars(first, last, out);
      if (ec != std::errc() || ptr != last) {
        fail(key, std::string("expected ") + (std::is_integral_v<T> ? "an integer" : "a number") + ", got " +
                      (v.text.empty() ? "nothing" : v.text));
      }
      return out;
    }
  }

  std::map<std::string, Value> values_;
  mutable std::vector<std::string> asked_;
};

// For an Options struct built in code rather than read (its validate()):
// throws OptionsError for `key`, with no location, when `value` is outside
// [lo, hi] (NaN included), in getInRange's words.
template <typename T>
void checkOptionRange(const std::string& key, const T& value, const T& lo, const T& hi) {
  if (value >= lo && value <= hi) return;
  throw OptionsError(key, {}, key + ": " + PluginOptions::rangeMessage(lo, hi, std::to_string(value)));
}

// The visitor that checks a plugin's table of ranged options (its
// Options::validate()): each (key, value, lo, hi) with checkOptionRange.
struct OptionRangeCheck {
  template <typename T, typename Bound>
  void operator()(const std::string& key, const T& value, Bound lo, Bound hi) const {
    checkOptionRange<T>(key, value, static_cast<T>(lo), static_cast<T>(hi));
  }
};

}  // namespace narrowgap
