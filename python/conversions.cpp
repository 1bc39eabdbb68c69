#include "python/conversions.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace felis::python {
namespace {

py::object scalar(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() != "?") return py::str(text);  // quoted: a string whatever it spells
  if (text == "true") return py::bool_(true);
  if (text == "false") return py::bool_(false);
  const char* begin = text.data();
  const char* end = begin + text.size();
  long long integer = 0;
  auto [int_end, int_error] = std::from_chars(begin, end, integer);
  if (int_error == std::errc() && int_end == end) return py::int_(integer);
  double number = 0.0;
  auto [float_end, float_error] = std::from_chars(begin, end, number);
  if (float_error == std::errc() && float_end == end) return py::float_(number);
  if (text == ".nan") return py::float_(std::numeric_limits<double>::quiet_NaN());
  if (text == ".inf") return py::float_(std::numeric_limits<double>::infinity());
  if (text == "-.inf") return py::float_(-std::numeric_limits<double>::infinity());
  return py::str(text);
}

py::object convert(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict out;
      for (const auto& item : node) out[py::str(item.first.Scalar())] = convert(item.second);
      return std::move(out);
    }
    case YAML::NodeType::Sequence: {
      py::list out;
      for (const auto& item : node) out.append(convert(item));
      return std::move(out);
    }
    case YAML::NodeType::Scalar:
      return scalar(node);
    default:
      return py::none();
  }
}

}  // namespace

std::vector<std::string> override_strings(const py::handle& overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) return out;
  for (const auto& item : py::cast<py::dict>(overrides)) {
    const std::string key = py::cast<std::string>(py::str(item.first));
    const py::handle value = item.second;
    std::string text;
    if (py::isinstance<py::str>(value))
      text = py::cast<std::string>(value);
    else if (py::isinstance<py::bool_>(value))
      text = value.cast<bool>() ? "true" : "false";
    else
      text = py::cast<std::string>(py::repr(value));
    out.push_back(key + "=" + text);
  }
  return out;
}

py::object yaml_to_python(const std::string& text) { return convert(YAML::Load(text)); }

py::array_t<double> to_array(const double* data, std::size_t n) {
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  double* target = out.mutable_data();
  for (std::size_t i = 0; i < n; ++i) target[i] = data[i];
  return out;
}

py::dict recording_columns(const sim::Recording& recording) {
  py::dict out;
  const std::size_t rows = recording.rows();
  const std::vector<std::string>& columns = recording.columns();
  for (std::size_t c = 0; c < columns.size(); ++c) {
    py::array_t<double> series(static_cast<py::ssize_t>(rows));
    double* target = series.mutable_data();
    for (std::size_t r = 0; r < rows; ++r) target[r] = recording.at(r, static_cast<int>(c));
    out[py::str(columns[c])] = series;
  }
  return out;
}

std::string path_string(const py::handle& path) {
  const py::object fspath = py::module_::import("os").attr("fspath")(path);
  if (py::isinstance<py::bytes>(fspath)) return py::cast<std::string>(fspath);
  return py::cast<std::string>(fspath);
}

}  // namespace felis::python
