#include "kb/dictionary.h"

#include <string_view>
#include <utility>

#include "base/check.h"

namespace faultbench::kb {

const Term& Dictionary::Terms::operator[](TermId id) const {
  const std::vector<Term>& terms = is_literal_id(id) ? literals : resources;
  const TermId index = id & ~kLiteralIdBit;
  FB_CHECK(index >= 1 && index <= terms.size());
  return terms[index - 1];
}

std::size_t Dictionary::TermHash::operator()(const Term& term) const {
  // boost::hash_combine's mixing over the kind and the three strings.
  std::size_t h = static_cast<std::size_t>(term.kind);
  for (const std::string* part : {&term.value, &term.datatype, &term.language}) {
    h ^= std::hash<std::string_view>{}(*part) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  }
  return h;
}

Dictionary::IdSet Dictionary::empty_ids(const Terms* terms, std::size_t buckets) {
  return IdSet(buckets, TermHash{terms}, TermEqual{terms});
}

Dictionary::Dictionary() : terms_(std::make_unique<Terms>()), ids_(empty_ids(terms_.get())) {}

Dictionary::Dictionary(const Dictionary& other)
    : terms_(std::make_unique<Terms>(*other.terms_)),
      ids_(empty_ids(terms_.get(), other.ids_.bucket_count())),
      next_blank_(other.next_blank_) {
  ids_.insert(other.ids_.begin(), other.ids_.end());
}

Dictionary::Dictionary(Dictionary&& other) noexcept
    : terms_(std::exchange(other.terms_, std::make_unique<Terms>())),
      ids_(std::exchange(other.ids_, empty_ids(other.terms_.get()))),
      next_blank_(std::exchange(other.next_blank_, 1)) {}

Dictionary& Dictionary::operator=(const Dictionary& other) {
  if (this != &other) *this = Dictionary(other);
  return *this;
}

Dictionary& Dictionary::operator=(Dictionary&& other) noexcept {
  if (this != &other) {
    terms_ = std::exchange(other.terms_, std::make_unique<Terms>());
    ids_ = std::exchange(other.ids_, empty_ids(other.terms_.get()));
    next_blank_ = std::exchange(other.next_blank_, 1);
  }
  return *this;
}

Dictionary::~Dictionary() = default;

TermId Dictionary::intern(const Term& term) {
  if (const auto it = ids_.find(term); it != ids_.end()) return *it;
  std::vector<Term>& terms = term.is_literal() ? terms_->literals : terms_->resources;
  FB_CHECK(terms.size() + 1 < kLiteralIdBit);
  terms.push_back(term);
  const TermId id = static_cast<TermId>(terms.size()) | (term.is_literal() ? kLiteralIdBit : 0u);
  ids_.insert(id);
  return id;
}

std::optional<TermId> Dictionary::find(const Term& term) const {
  const auto it = ids_.find(term);
  if (it == ids_.end()) return std::nullopt;
  return *it;
}

const Term& Dictionary::term(TermId id) const { return (*terms_)[id]; }

void Dictionary::for_each(const std::function<void(TermId, const Term&)>& visit) const {
  for (std::size_t i = 0; i < terms_->resources.size(); ++i) {
    visit(static_cast<TermId>(i + 1), terms_->resources[i]);
  }
  for (std::size_t i = 0; i < terms_->literals.size(); ++i) {
    visit(static_cast<TermId>(i + 1) | kLiteralIdBit, terms_->literals[i]);
  }
}

TermId Dictionary::fresh_blank() {
  for (;;) {
    Term candidate = Term::blank(std::string("g").append(std::to_string(next_blank_++)));
    if (!find(candidate)) return intern(candidate);
  }
}

}  // namespace faultbench::kb
