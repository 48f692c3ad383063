#pragma once
// Strict reading of YAML configuration into plain structs. Every key of a mapping must be
// read (finish() reports the first one that was not), and every error names the file, line,
// column and key path: a misspelt key fails loudly instead of silently keeping a default.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace faultbench::robots {

namespace internal {
struct ConfigNodeData;
}

// One node of a YAML document, read strictly. Cheap to copy (it shares the document).
class ConfigNode {
 public:
  // Parses a YAML file; throws base::InputError naming the file (and line) on failure.
  static ConfigNode load_file(const std::string& path);
  // Parses YAML text; source_name stands in for the file name in messages.
  static ConfigNode load_string(const std::string& text, const std::string& source_name);

  // Optional scalar fields: keep the default when the key is absent; throw when it has the
  // wrong type or lies outside [min, max].
  void read(const std::string& key, double& field, double min = -1e300, double max = 1e300) const;
  void read(const std::string& key, int& field, int min = -2147483647, int max = 2147483647) const;
  void read(const std::string& key, std::uint64_t& field) const;
  void read(const std::string& key, bool& field) const;
  void read(const std::string& key, std::string& field) const;
  void read(const std::string& key, std::vector<double>& field) const;
  void read(const std::string& key, std::vector<std::string>& field) const;
  // The same, but the key must be present.
  template <class T, class... Range>
  void require(const std::string& key, T& field, Range... range) const {
    expect_key(key);
    read(key, field, range...);
  }

  // A required name that becomes a file or directory name (a scenario's, a campaign's): one
  // path component of letters, digits, '_', '-' and '.', not starting with '.', so that no
  // name (`../x`) can write outside the directory it is meant for.
  void require_file_name(const std::string& key, std::string& field) const;

  bool has(const std::string& key) const;
  // A child mapping or sequence; throws if absent.
  ConfigNode child(const std::string& key) const;
  std::optional<ConfigNode> optional_child(const std::string& key) const;
  // The elements of this sequence node.
  std::vector<ConfigNode> items() const;
  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  // This scalar as a string (for enumerations read by the caller).
  std::string scalar() const;
  // The keys of this mapping, in file order.
  std::vector<std::string> keys() const;

  // Throws for the first key of this mapping that nothing read.
  void finish() const;
  // Throws an InputError at this node: "FILE:LINE:COL: PATH: message".
  [[noreturn]] void fail(const std::string& message) const;
  // Throws an InputError at the value of key: "FILE:LINE:COL: PATH.key: message".
  [[noreturn]] void fail_at(const std::string& key, const std::string& message) const;
  // "FILE:LINE:COL" of this node.
  std::string location() const;
  // Dotted key path of this node from the document root ("faults[0].onset").
  const std::string& path() const;
  const std::string& source() const;

 private:
  explicit ConfigNode(std::shared_ptr<internal::ConfigNodeData> data) : data_(std::move(data)) {}
  void expect_key(const std::string& key) const;
  ConfigNode at(const std::string& key) const;

  std::shared_ptr<internal::ConfigNodeData> data_;
};

}  // namespace faultbench::robots
