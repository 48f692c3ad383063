#include "diagnosis/parsed_ontology.h"

#include "kb/rdf_io.h"
#include "kb/store.h"

namespace faultbench::diagnosis {

ParsedOntology::Parsed ParsedOntology::get(const std::vector<std::string>& files) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (parsed_.store == nullptr || files != files_) {
    auto store = std::make_shared<kb::Store>();
    for (const std::string& file : files) kb::read_rdf_file(*store, kb::Graph::kAsserted, file);
    auto rules = std::make_shared<const std::vector<kb::SwrlRule>>(
        kb::read_swrl_rules(*store, kb::Graph::kAsserted));
    parsed_ = {std::move(store), std::move(rules)};
    files_ = files;
  }
  return parsed_;
}

}  // namespace faultbench::diagnosis
