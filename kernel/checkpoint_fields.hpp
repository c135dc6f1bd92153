#pragma once
// The fields of a Checkpoint (checkpoint.hpp) declared once each: a field is its name, a
// reference to where the simulation keeps it and, for a scalar, where format 1 kept it
// (checkpoint_format.hpp). `write_checkpoint_fields` stores a table of fields (a tuple) into a
// Checkpoint and `read_checkpoint_fields` restores them from any format this build reads, so
// that adding a field is one line of the table (Simulation::checkpoint_fields).
//
// How each type is stored:
//   std::vector<double>          reals, as is
//   std::vector<std::int32_t>    integers, widened
//   double                       reals, one value
//   integers, bool, enums        integers, one value (bool as 0 or 1, an enum as its value)
//   ContactLawKind               texts, by name (contact_law_kind.hpp); formats 1 and 2 kept it
//                                as the integer flag "frictional" (1: hertz_mindlin_tsuji)

#include <fmt/format.h>

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "checkpoint.hpp"
#include "checkpoint_format.hpp"
#include "contact_law_kind.hpp"

namespace orowan::kernel {

// Where format 1 kept a scalar: element `index` of the positional array `array` (reals
// "scalars" and "core_tracker", integers "state"); none for arrays.
struct Format1Place {
  const char* array = nullptr;
  std::size_t index = 0;
};

template <class T>
struct CheckpointField {
  const char* name;
  T& value;
  Format1Place format1;
};

template <class T>
CheckpointField<T> checkpoint_field(const char* name, T& value, Format1Place format1 = {}) {
  return {name, value, format1};
}

// A scalar stored as one integer.
template <class T>
concept IntegerScalar = (std::integral<T> || std::is_enum_v<T>)&&!std::same_as<T, ContactLawKind>;

// --- writing ---

inline void write_field(Checkpoint& c, const char* name, const std::vector<double>& value) {
  c.reals[name] = value;
}
inline void write_field(Checkpoint& c, const char* name, const std::vector<std::int32_t>& value) {
  c.integers[name] = std::vector<std::int64_t>(value.begin(), value.end());
}
inline void write_field(Checkpoint& c, const char* name, double value) {
  c.reals[name] = {value};
}
template <IntegerScalar T>
void write_field(Checkpoint& c, const char* name, T value) {
  c.integers[name] = {static_cast<std::int64_t>(value)};
}
inline void write_field(Checkpoint& c, const char* name, ContactLawKind value) {
  c.texts[name] = std::string(contact_law_name(value));
}

// A checkpoint of the current format holding every field of `fields`.
template <class... T>
Checkpoint write_checkpoint_fields(const std::tuple<CheckpointField<T>...>& fields) {
  Checkpoint c;
  c.integers["format"] = {checkpoint_format};
  std::apply([&](const auto&... field) { (write_field(c, field.name, field.value), ...); }, fields);
  return c;
}

// --- reading ---

// The entries of a checkpoint of any format this build reads; throws std::invalid_argument
// naming a missing entry or an unreadable format.
class CheckpointReader {
 public:
  explicit CheckpointReader(const Checkpoint& checkpoint) : c_(checkpoint) {
    format_ = c_.integers.contains("format") ? integer("format").at(0) : 1;
    if (format_ < 1 || format_ > checkpoint_format) {
      throw std::invalid_argument(
          fmt::format("checkpoint format {} is not one this build reads (1 to {})", format_,
                      checkpoint_format));
    }
  }

  void read(const char* name, std::vector<double>& value, Format1Place) const {
    value = real(name);
  }
  void read(const char* name, std::vector<std::int32_t>& value, Format1Place) const {
    const std::vector<std::int64_t>& stored = integer(name);
    value.assign(stored.begin(), stored.end());
  }
  void read(const char* name, double& value, Format1Place format1) const {
    value = format_ >= 2 ? real(name).at(0) : format1_scalar<double>(format1);
  }
  template <IntegerScalar T>
  void read(const char* name, T& value, Format1Place format1) const {
    value = format_ >= 2 ? static_cast<T>(integer(name).at(0)) : format1_scalar<T>(format1);
  }
  void read(const char* name, ContactLawKind& value, Format1Place format1) const {
    if (format_ < 3) {
      const std::int64_t frictional =
          format_ >= 2 ? integer("frictional").at(0) : format1_scalar<std::int64_t>(format1);
      value = frictional != 0 ? ContactLawKind::hertz_mindlin_tsuji : ContactLawKind::hertz_tsuji;
      return;
    }
    const auto it = c_.texts.find(name);
    if (it == c_.texts.end()) throw missing(name);
    const std::optional<ContactLawKind> kind = parse_contact_law(it->second);
    if (!kind) {
      throw std::invalid_argument(
          fmt::format("checkpoint names an unknown contact law '{}'", it->second));
    }
    value = *kind;
  }

 private:
  static std::invalid_argument missing(const std::string& name) {
    return std::invalid_argument(fmt::format("checkpoint lacks '{}'", name));
  }
  const std::vector<double>& real(const std::string& name) const {
    const auto it = c_.reals.find(name);
    if (it == c_.reals.end()) throw missing(name);
    return it->second;
  }
  const std::vector<std::int64_t>& integer(const std::string& name) const {
    const auto it = c_.integers.find(name);
    if (it == c_.integers.end()) throw missing(name);
    return it->second;
  }
  // A format-1 scalar, from its positional array among the reals or else the integers (a bool
  // from a real array is the test value != 0).
  template <class T>
  T format1_scalar(Format1Place place) const {
    if (place.array == nullptr) throw std::invalid_argument("a scalar without a place in format 1");
    if (const auto it = c_.reals.find(place.array); it != c_.reals.end()) {
      return static_cast<T>(it->second.at(place.index));
    }
    return static_cast<T>(integer(place.array).at(place.index));
  }

  const Checkpoint& c_;
  std::int64_t format_ = 1;
};

// Restores every field of `fields` from `checkpoint`.
template <class... T>
void read_checkpoint_fields(const Checkpoint& checkpoint,
                            const std::tuple<CheckpointField<T>...>& fields) {
  const CheckpointReader reader(checkpoint);
  std::apply(
      [&](const auto&... field) { (reader.read(field.name, field.value, field.format1), ...); },
      fields);
}

}  // namespace orowan::kernel
