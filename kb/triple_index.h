#pragma once
// One graph's triples in the layout of RDFox's triple table: rows of (s, p, o) with three
// "next" links that thread every row into one list per subject, per predicate and per object,
// and an open-addressing hash of the rows for membership; the rows of a subject with many
// triples are threaded besides into one list per (subject, predicate) pair. About 24 bytes a
// row plus the hash and the per-term list heads, with O(1) insertion and removal.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "kb/triple.h"

namespace faultbench::kb {

class TripleIndex {
 public:
  TripleIndex() = default;
  // A deep copy: the same rows, lists and hash, so the copy answers and grows as the original.
  TripleIndex(const TripleIndex& other);
  TripleIndex& operator=(const TripleIndex& other);
  TripleIndex(TripleIndex&&) noexcept = default;
  TripleIndex& operator=(TripleIndex&&) noexcept = default;
  ~TripleIndex() = default;

  // Adds `t`; false when it was already present.
  bool insert(const Triple& t);
  // Removes `t`; false when it was absent.
  bool erase(const Triple& t);
  // True when `t` is present.
  bool contains(const Triple& t) const;
  // Calls `visit` for every triple matching `pattern`, through the list of a bound position
  // (the shorter one when two are bound). `visit` must not change this index.
  void for_each(const TriplePattern& pattern,
                const std::function<void(const Triple&)>& visit) const;
  // The same with any callable, inlined into the caller (the reasoner's joins).
  template <typename Visit>
  void visit_matches(const TriplePattern& pattern, Visit&& visit) const;
  // True when some triple matches `pattern`; stops at the first.
  bool any(const TriplePattern& pattern) const;
  // At most how many rows a walk for `pattern` reads, from the kept subject and predicate counts
  // alone (O(1); with neither bound, the index's size).
  std::size_t walk_bound(const TriplePattern& pattern) const;
  // How many triples are present.
  std::size_t size() const { return size_; }
  // Removes every triple.
  void clear();
  // Removes every triple in time proportional to the rows rather than to the largest term id,
  // keeping the memory: for a small scratch index refilled over and over with triples of a
  // large dictionary. It then behaves as a new index.
  void reset();
  // Bytes held by rows, hash slots and list heads (capacity, not just use).
  std::size_t memory_bytes() const;

 private:
  using RowId = std::uint32_t;
  static constexpr RowId kNoRow = 0xffffffffu;
  static constexpr std::size_t kPageBits = 12;  // rows are allocated 4096 at a time
  static constexpr std::size_t kPageSize = std::size_t{1} << kPageBits;
  static constexpr std::size_t kShortList = 16;  // contains() walks a list up to this long...
  static constexpr std::size_t kCachedSlots = std::size_t{1} << 15;  // ...past this many slots

  // A removed row keeps its links (other rows point through it) and has s == kAnyTerm.
  struct Row {
    TermId s, p, o;
    RowId next[3];  // the next row with the same s, p, o respectively
  };
  static constexpr int kPairList = 3;  // walk_position's answer for the (s, p) pair's list

  // A (subject, predicate) pair's list, kept for the subjects with more than kShortList
  // triples: a tick's hundred features each join the tick's others, and its subject list alone
  // made every such join walk the hundred. Subjects with fewer (telemetry observations of ten)
  // take no entry and their rows no pair link (pair_next_), so the index stays small. An entry
  // stays, its count at 0, after its last row is removed, until the table next grows or the rows
  // are compacted.
  struct Pair {
    TermId s = kAnyTerm, p = kAnyTerm;  // s == kAnyTerm: an empty entry
    RowId head = kNoRow;
    std::uint32_t count = 0;  // live rows
  };

  static TermId position(const Triple& t, int pos) { return pos == 0 ? t.s : pos == 1 ? t.p : t.o; }
  // The entry of the pair (s, p), or the empty entry where it would go.
  std::size_t find_pair(TermId s, TermId p) const;
  const Pair* pair(TermId s, TermId p) const;
  // The entry of (s, p), made when absent (growing the table).
  Pair& pair_entry(TermId s, TermId p);
  void grow_pairs();
  bool paired(TermId s) const { return s < paired_.size() && paired_[s] != 0; }
  // Threads the live rows of subject `s` into pair lists, from now on.
  void pair_subject(TermId s);
  void link_pair(RowId id);
  static bool row_matches(const TriplePattern& pattern, const Row& r) {
    return r.s != kAnyTerm && (pattern.p == kAnyTerm || r.p == pattern.p) &&
           (pattern.o == kAnyTerm || r.o == pattern.o) &&
           (pattern.s == kAnyTerm || r.s == pattern.s);
  }
  Row& row(RowId id) { return pages_[id >> kPageBits][id & (kPageSize - 1)]; }
  const Row& row(RowId id) const { return pages_[id >> kPageBits][id & (kPageSize - 1)]; }
  // The hash slot holding `t`, or the empty slot where it would go.
  std::size_t find_slot(const Triple& t) const;
  void grow_hash();
  // Rebuilds rows, lists and hash from the live rows once removed rows outnumber them.
  void compact();
  void link(RowId id);
  // The list heads of `term` in position `pos` (0 s, 1 p, 2 o): literal objects have their own.
  const std::vector<RowId>& heads_for(int pos, TermId term) const {
    return pos == 2 && is_literal_id(term) ? literal_heads_ : heads_[pos];
  }
  // The first row of the list of `term` in position `pos`, or kNoRow.
  RowId first_row(int pos, TermId term) const;
  // The first row of the list that walk_position(pattern) chose.
  RowId first_row(const TriplePattern& pattern, int pos) const {
    if (pos != kPairList) return first_row(pos, position(pattern, pos));
    const Pair* entry = pair(pattern.s, pattern.p);
    return entry == nullptr ? kNoRow : entry->head;
  }
  // The position whose list answers `pattern` (kPairList when subject and predicate are bound
  // and the object is not; -1: no position bound, scan the rows).
  int walk_position(const TriplePattern& pattern) const;
  // Whether the list of `term` in position `pos` has at most `n` rows (walking at most n + 1).
  bool list_at_most(int pos, TermId term, std::size_t n) const;
  // The live triples with `term` in position `pos` (0 subject, 1 predicate).
  std::size_t count(int pos, TermId term) const {
    return term < counts_[pos].size() ? counts_[pos][term] : 0;
  }
  std::vector<RowId>& heads_for(int pos, TermId term) {
    return pos == 2 && is_literal_id(term) ? literal_heads_ : heads_[pos];
  }

  std::vector<std::unique_ptr<Row[]>> pages_;
  RowId row_count_ = 0;                      // rows ever allocated since the last compaction
  std::size_t size_ = 0;                     // live rows
  std::vector<RowId> slots_;                 // kNoRow empty, kTombstone removed, else a live row
  std::size_t used_slots_ = 0;               // live plus tombstone slots
  std::array<std::vector<RowId>, 3> heads_;  // [position][term id]: first row of its list
  std::vector<RowId> literal_heads_;  // objects that are literals, by id without kLiteralIdBit
  // Live rows per subject id and per predicate id (not per object: literal objects are about
  // one a triple). A pattern with a bound subject and predicate walks the shorter list without
  // racing them, and a membership test walks a short subject list instead of probing the hash.
  std::array<std::vector<std::uint32_t>, 2> counts_;
  std::vector<Pair> pairs_;  // open addressing, a power of two in size
  std::size_t used_pairs_ = 0;
  std::vector<char> paired_;      // [subject id]: its rows are in pair lists
  std::vector<RowId> pair_next_;  // [row]: the next row of its pair's list, for paired rows
};

template <typename Visit>
void TripleIndex::visit_matches(const TriplePattern& pattern, Visit&& visit) const {
  if (pattern.s != kAnyTerm && pattern.p != kAnyTerm && pattern.o != kAnyTerm) {
    if (contains(pattern)) visit(pattern);
    return;
  }
  const int pos = walk_position(pattern);
  if (pos < 0) {
    for (RowId id = 0; id < row_count_; ++id) {
      const Row& r = row(id);
      if (r.s != kAnyTerm) visit(Triple{r.s, r.p, r.o});
    }
    return;
  }
  if (pos == kPairList) {
    for (RowId id = first_row(pattern, pos); id != kNoRow; id = pair_next_[id]) {
      const Row& r = row(id);
      if (r.s != kAnyTerm) visit(Triple{r.s, r.p, r.o});
    }
    return;
  }
  for (RowId id = first_row(pattern, pos); id != kNoRow;) {
    const Row& r = row(id);
    if (row_matches(pattern, r)) visit(Triple{r.s, r.p, r.o});
    id = r.next[pos];
  }
}

}  // namespace faultbench::kb
