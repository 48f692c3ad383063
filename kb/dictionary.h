#pragma once
// Dictionary encoding: each distinct term gets a compact integer id, so triples are three
// 32-bit numbers and joins compare integers, never strings.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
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
  Dictionary();
  Dictionary(const Dictionary& other);
  // A moved-from dictionary is empty and usable (the move allocates its new, empty terms).
  Dictionary(Dictionary&& other) noexcept;
  Dictionary& operator=(const Dictionary& other);
  Dictionary& operator=(Dictionary&& other) noexcept;
  ~Dictionary();

  // The id of `term`, adding it when new.
  TermId intern(const Term& term);
  // The id of `term` when it is known.
  std::optional<TermId> find(const Term& term) const;
  // The term with id `id`, which this dictionary gave out.
  const Term& term(TermId id) const;
  // How many terms are known.
  std::size_t size() const { return terms_->resources.size() + terms_->literals.size(); }
  // Calls `visit` for every term, IRIs and blank nodes first, each in id order.
  void for_each(const std::function<void(TermId, const Term&)>& visit) const;
  // A blank node whose label no term of this dictionary uses yet ("g1", "g2", ...).
  TermId fresh_blank();

 private:
  struct Terms {
    std::vector<Term> resources;  // IRIs and blank nodes: [id - 1]
    std::vector<Term> literals;   // [(id & ~kLiteralIdBit) - 1]
    const Term& operator[](TermId id) const;
  };
  // The id set hashes and compares the terms the ids name, and takes a Term to look one up
  // (heterogeneous look-up), so interning builds no key. Both point at the Terms, which a move
  // leaves where they are.
  struct TermHash {
    using is_transparent = void;  // NOLINT(readability-identifier-naming): the standard's name
    const Terms* terms;
    std::size_t operator()(const Term& term) const;
    std::size_t operator()(TermId id) const { return (*this)((*terms)[id]); }
  };
  struct TermEqual {
    using is_transparent = void;  // NOLINT(readability-identifier-naming): the standard's name
    const Terms* terms;
    bool operator()(TermId a, TermId b) const { return a == b; }
    bool operator()(const Term& a, TermId b) const { return a == (*terms)[b]; }
    bool operator()(TermId a, const Term& b) const { return (*terms)[a] == b; }
  };
  using IdSet = std::unordered_set<TermId, TermHash, TermEqual>;
  // An empty id set over `terms`.
  static IdSet empty_ids(const Terms* terms, std::size_t buckets = 0);

  std::unique_ptr<Terms> terms_;
  IdSet ids_;
  std::uint64_t next_blank_ = 1;
};

}  // namespace faultbench::kb
