#pragma once
// One description per record: each field's JSON key, where it lives in the struct and the scale
// from SI to the file's unit, listed once. Both directions of the JSON walk the same list, so a
// field cannot be written under one key and read under another, or written and never read.
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace drpack::record {

using nlohmann::json;

template <class R>
struct Field {
  const char* key;
  std::function<void(const R&, json&)> write;
  std::function<void(const json&, R&)> read;
};
template <class R>
using Fields = std::vector<Field<R>>;

// A quantity that could not be measured is NaN in the struct and null in the file.
inline json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
inline double number(const json& j) { return j.is_number() ? j.get<double>() : NAN; }

// A number, a count, a flag or a text; a double is written divided by `scale` (its unit in the
// file) and read multiplied by it.
template <class R, class T>
Field<R> value(const char* key, T R::*member, double scale = 1.0) {
  if constexpr (std::is_floating_point_v<T>)
    return {key, [=](const R& r, json& j) { j[key] = number_or_null(r.*member / scale); },
            [=](const json& j, R& r) { r.*member = number(j.at(key)) * scale; }};
  else
    return {key, [=](const R& r, json& j) { j[key] = r.*member; },
            [=](const json& j, R& r) { r.*member = j.at(key).template get<T>(); }};
}

// A field with its own JSON form: to(value) and of(json).
template <class R, class T>
Field<R> custom(const char* key, T R::*member, std::function<json(const T&)> to,
                std::function<T(const json&)> of) {
  return {key, [=](const R& r, json& j) { j[key] = to(r.*member); },
          [=](const json& j, R& r) { r.*member = of(j.at(key)); }};
}

template <class R>
json to_json(const R& r, const Fields<R>& fields) {
  json j = json::object();
  for (const Field<R>& f : fields) f.write(r, j);
  return j;
}
template <class R>
R from_json(const json& j, const Fields<R>& fields) {
  R r{};
  for (const Field<R>& f : fields) f.read(j, r);
  return r;
}

// A nested record, and one that may be absent (written only when present).
template <class R, class T>
Field<R> nested(const char* key, T R::*member, const Fields<T>& fields) {
  return {key, [=](const R& r, json& j) { j[key] = to_json(r.*member, fields); },
          [=](const json& j, R& r) { r.*member = from_json<T>(j.at(key), fields); }};
}
template <class R, class T>
Field<R> optional_nested(const char* key, std::optional<T> R::*member, const Fields<T>& fields) {
  return {key,
          [=](const R& r, json& j) {
            if (r.*member) j[key] = to_json(*(r.*member), fields);
          },
          [=](const json& j, R& r) {
            if (j.contains(key) && !j[key].is_null()) r.*member = from_json<T>(j[key], fields);
          }};
}
template <class R, class T>
Field<R> list(const char* key, std::vector<T> R::*member, const Fields<T>& fields) {
  return {key,
          [=](const R& r, json& j) {
            json rows = json::array();
            for (const T& row : r.*member) rows.push_back(to_json(row, fields));
            j[key] = rows;
          },
          [=](const json& j, R& r) {
            for (const json& row : j.at(key)) (r.*member).push_back(from_json<T>(row, fields));
          }};
}

}  // namespace drpack::record
