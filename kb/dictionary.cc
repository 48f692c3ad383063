#include "kb/dictionary.h"

#include "base/check.h"

namespace faultbench::kb {

namespace {

// One string per term: the kind, the value, then datatype and language after NUL separators,
// which no IRI or lexical form the readers accept contains.
std::string key_of(const Term& term) {
  const char kind = static_cast<char>('0' + static_cast<int>(term.kind));
  if (!term.is_literal()) return std::string(1, kind).append(term.value);
  return std::string(1, kind)
      .append(term.value)
      .append(1, '\0')
      .append(term.datatype)
      .append(1, '\0')
      .append(term.language);
}

}  // namespace

TermId Dictionary::intern(const Term& term) {
  auto [it, inserted] = by_key_.try_emplace(key_of(term), 0);
  if (inserted) {
    std::vector<Term>& terms = term.is_literal() ? literals_ : resources_;
    FB_CHECK(terms.size() + 1 < kLiteralIdBit);
    terms.push_back(term);
    it->second = static_cast<TermId>(terms.size()) | (term.is_literal() ? kLiteralIdBit : 0u);
  }
  return it->second;
}

std::optional<TermId> Dictionary::find(const Term& term) const {
  const auto it = by_key_.find(key_of(term));
  if (it == by_key_.end()) return std::nullopt;
  return it->second;
}

const Term& Dictionary::term(TermId id) const {
  const std::vector<Term>& terms = is_literal_id(id) ? literals_ : resources_;
  const TermId index = id & ~kLiteralIdBit;
  FB_CHECK(index >= 1 && index <= terms.size());
  return terms[index - 1];
}

void Dictionary::for_each(const std::function<void(TermId, const Term&)>& visit) const {
  for (std::size_t i = 0; i < resources_.size(); ++i) {
    visit(static_cast<TermId>(i + 1), resources_[i]);
  }
  for (std::size_t i = 0; i < literals_.size(); ++i) {
    visit(static_cast<TermId>(i + 1) | kLiteralIdBit, literals_[i]);
  }
}

TermId Dictionary::fresh_blank() {
  for (;;) {
    Term candidate = Term::blank(std::string("g").append(std::to_string(next_blank_++)));
    if (!find(candidate)) return intern(candidate);
  }
}

}  // namespace faultbench::kb
