#pragma once
// Dictionary encoding: each distinct term gets a compact integer id, so triples are three
// 32-bit numbers and joins compare integers, never strings.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kb/term.h"

namespace faultbench::kb {

// A term's id; ids start at 1, so 0 can stand for "any term" in patterns.
using TermId = std::uint32_t;

// The wildcard id of a triple pattern.
inline constexpr TermId kAnyTerm = 0;

// Literals take their ids from a range of their own, marked by the top bit, so that indexes
// over subjects and predicates (never literals) only span the IRIs and blank nodes.
inline constexpr TermId kLiteralIdBit = 0x80000000u;

// True when `id` names a literal.
inline bool is_literal_id(TermId id) { return (id & kLiteralIdBit) != 0; }

// Maps terms to ids and back; ids are dense and never reused.
class Dictionary {
 public:
  // The id of `term`, adding it when new.
  TermId intern(const Term& term);
  // The id of `term` when it is known.
  std::optional<TermId> find(const Term& term) const;
  // The term with id `id`, which this dictionary gave out.
  const Term& term(TermId id) const;
  // How many terms are known.
  std::size_t size() const { return resources_.size() + literals_.size(); }
  // Calls `visit` for every term, IRIs and blank nodes first, each in id order.
  void for_each(const std::function<void(TermId, const Term&)>& visit) const;
  // A blank node whose label no term of this dictionary uses yet ("g1", "g2", ...).
  TermId fresh_blank();

 private:
  std::vector<Term> resources_;                     // IRIs and blank nodes: [id - 1]
  std::vector<Term> literals_;                      // [(id & ~kLiteralIdBit) - 1]
  std::unordered_map<std::string, TermId> by_key_;  // see key_of() in dictionary.cc
  std::uint64_t next_blank_ = 1;
};

}  // namespace faultbench::kb
