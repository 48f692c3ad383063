#include "robots/config_node.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "base/error.h"
#include "base/file_bytes.h"

namespace faultbench::robots {

namespace internal {
struct ConfigNodeData {
  YAML::Node node;
  std::string source;
  std::string path;
  std::set<std::string> used_keys;
  std::map<std::string, std::shared_ptr<ConfigNodeData>> children;
  std::vector<std::shared_ptr<ConfigNodeData>> items;
  bool items_built = false;
};
}  // namespace internal

namespace {

using internal::ConfigNodeData;

std::string mark_text(const std::string& source, const YAML::Mark& mark) {
  std::ostringstream out;
  out << source;
  if (mark.line >= 0) out << ':' << mark.line + 1 << ':' << mark.column + 1;
  return out.str();
}

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// A value as one line for a message: YAML::Dump writes a list or mapping in block style,
// over several lines.
std::string one_line(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

// A key given twice in one mapping is an error at its second place: YAML forbids it, and
// yaml-cpp would quietly keep the first value.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& source,
                           const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      refuse_duplicate_keys(node[i], source, path + "[" + std::to_string(i) + "]");
    }
  } else if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : node) {
      const std::string key = one_line(kv.first);
      const auto [first, fresh] = seen.emplace(key, kv.first.Mark());
      if (!fresh) {
        throw base::InputError(mark_text(source, kv.first.Mark()) + ": " + join_path(path, key) +
                               ": duplicate key '" + key + "' (first at line " +
                               std::to_string(first->second.line + 1) + ")");
      }
      refuse_duplicate_keys(kv.second, source, join_path(path, key));
    }
  }
}

}  // namespace

ConfigNode ConfigNode::load_file(const std::string& path) {
  return load_string(base::read_input_file(path, "YAML file"), path);
}

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& source_name) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw base::InputError(mark_text(source_name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (!node.IsMap()) {
    throw base::InputError(source_name + ": expected a mapping of keys at the top level");
  }
  refuse_duplicate_keys(node, source_name, "");
  auto data = std::make_shared<ConfigNodeData>();
  data->node = node;
  data->source = source_name;
  return ConfigNode(data);
}

bool ConfigNode::has(const std::string& key) const {
  return data_->node.IsMap() && data_->node[key].IsDefined() && !data_->node[key].IsNull();
}

void ConfigNode::expect_key(const std::string& key) const {
  if (!data_->node.IsMap()) fail("expected a mapping");
  if (!has(key)) fail("missing required key '" + key + "'");
}

ConfigNode ConfigNode::at(const std::string& key) const {
  expect_key(key);
  data_->used_keys.insert(key);
  auto& slot = data_->children[key];
  if (!slot) {
    slot = std::make_shared<ConfigNodeData>();
    slot->node = data_->node[key];
    slot->source = data_->source;
    slot->path = join_path(data_->path, key);
  }
  return ConfigNode(slot);
}

ConfigNode ConfigNode::child(const std::string& key) const {
  ConfigNode section = at(key);
  // A section given as one value (`mission: 42`) would otherwise read as an empty one, every
  // field at its default.
  if (section.is_scalar()) {
    section.fail("expected a mapping of keys or a list, got '" + section.data_->node.Scalar() +
                 "'");
  }
  return section;
}

std::optional<ConfigNode> ConfigNode::optional_child(const std::string& key) const {
  if (!has(key)) {
    if (data_->node.IsMap() && data_->node[key].IsDefined()) data_->used_keys.insert(key);
    return std::nullopt;
  }
  return child(key);
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!data_->node.IsSequence()) fail("expected a list");
  if (!data_->items_built) {
    for (std::size_t i = 0; i < data_->node.size(); ++i) {
      auto item = std::make_shared<ConfigNodeData>();
      item->node = data_->node[i];
      item->source = data_->source;
      item->path = data_->path + "[" + std::to_string(i) + "]";
      data_->items.push_back(item);
    }
    data_->items_built = true;
  }
  std::vector<ConfigNode> out;
  for (const auto& item : data_->items) out.push_back(ConfigNode(item));
  return out;
}

bool ConfigNode::is_map() const { return data_->node.IsMap(); }
bool ConfigNode::is_sequence() const { return data_->node.IsSequence(); }
bool ConfigNode::is_scalar() const { return data_->node.IsScalar(); }

std::string ConfigNode::scalar() const {
  if (!data_->node.IsScalar()) fail("expected a single value");
  return data_->node.Scalar();
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  if (!data_->node.IsMap()) return out;
  for (const auto& kv : data_->node) out.push_back(kv.first.Scalar());
  return out;
}

void ConfigNode::read(const std::string& key, double& field, double min, double max) const {
  if (!has(key)) return (void)optional_child(key);
  const ConfigNode value = at(key);
  double parsed = 0.0;
  try {
    if (!value.is_scalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
    parsed = value.data_->node.as<double>();
  } catch (const YAML::Exception&) {
    value.fail("expected a number, got '" + one_line(value.data_->node) + "'");
  }
  if (std::isnan(parsed)) value.fail("expected a number, got NaN");
  if (parsed < min || parsed > max) {
    std::ostringstream msg;
    msg << "value " << parsed << " is out of range [" << min << ", " << max << "]";
    value.fail(msg.str());
  }
  field = parsed;
}

void ConfigNode::read(const std::string& key, int& field, int min, int max) const {
  if (!has(key)) return (void)optional_child(key);
  const ConfigNode value = at(key);
  long long parsed = 0;
  try {
    if (!value.is_scalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
    parsed = value.data_->node.as<long long>();
  } catch (const YAML::Exception&) {
    value.fail("expected an integer, got '" + one_line(value.data_->node) + "'");
  }
  if (parsed < min || parsed > max) {
    value.fail("value " + std::to_string(parsed) + " is out of range [" + std::to_string(min) +
               ", " + std::to_string(max) + "]");
  }
  field = static_cast<int>(parsed);
}

void ConfigNode::read(const std::string& key, std::uint64_t& field) const {
  if (!has(key)) return (void)optional_child(key);
  const ConfigNode value = at(key);
  try {
    if (!value.is_scalar() || value.scalar().starts_with('-')) {
      throw YAML::Exception(YAML::Mark(), "not unsigned");
    }
    field = value.data_->node.as<std::uint64_t>();
  } catch (const YAML::Exception&) {
    value.fail("expected a non-negative integer, got '" + one_line(value.data_->node) + "'");
  }
}

void ConfigNode::read(const std::string& key, bool& field) const {
  if (!has(key)) return (void)optional_child(key);
  const ConfigNode value = at(key);
  try {
    if (!value.is_scalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
    field = value.data_->node.as<bool>();
  } catch (const YAML::Exception&) {
    value.fail("expected true or false, got '" + one_line(value.data_->node) + "'");
  }
}

void ConfigNode::read(const std::string& key, std::string& field) const {
  if (!has(key)) return (void)optional_child(key);
  field = at(key).scalar();
}

void ConfigNode::require_file_name(const std::string& key, std::string& field) const {
  require(key, field);
  const bool allowed = std::all_of(field.begin(), field.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (field.empty() || field.front() == '.' || !allowed || field.size() > 200) {
    at(key).fail("'" + field +
                 "' cannot name a file: use letters, digits, '_', '-' and '.' (not first), at "
                 "most 200");
  }
}

void ConfigNode::read(const std::string& key, std::vector<double>& field) const {
  if (!has(key)) return (void)optional_child(key);
  const ConfigNode list = at(key);
  std::vector<double> out;
  for (const ConfigNode& item : list.items()) {
    try {
      if (!item.is_scalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
      out.push_back(item.data_->node.as<double>());
    } catch (const YAML::Exception&) {
      item.fail("expected a number");
    }
  }
  field = std::move(out);
}

void ConfigNode::read(const std::string& key, std::vector<std::string>& field) const {
  if (!has(key)) return (void)optional_child(key);
  std::vector<std::string> out;
  for (const ConfigNode& item : at(key).items()) out.push_back(item.scalar());
  field = std::move(out);
}

void ConfigNode::finish() const {
  if (!data_->node.IsMap()) return;
  for (const auto& kv : data_->node) {
    const std::string key = kv.first.Scalar();
    if (!data_->used_keys.count(key)) {
      throw base::InputError(mark_text(data_->source, kv.first.Mark()) + ": " +
                             join_path(data_->path, key) + ": unknown key '" + key + "'");
    }
  }
}

void ConfigNode::fail(const std::string& message) const {
  throw base::InputError(location() + ": " + (data_->path.empty() ? "" : data_->path + ": ") +
                         message);
}

void ConfigNode::fail_at(const std::string& key, const std::string& message) const {
  if (has(key)) at(key).fail(message);
  throw base::InputError(location() + ": " + join_path(data_->path, key) + ": " + message);
}

std::string ConfigNode::location() const { return mark_text(data_->source, data_->node.Mark()); }
const std::string& ConfigNode::path() const { return data_->path; }
const std::string& ConfigNode::source() const { return data_->source; }

}  // namespace faultbench::robots
