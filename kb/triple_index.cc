#include "kb/triple_index.h"

#include <algorithm>

#include "base/check.h"

namespace faultbench::kb {

namespace {

constexpr std::uint32_t kTombstone = 0xfffffffeu;

std::size_t hash_of(const Triple& t) {
  // 64-bit mix of the three ids (a SplitMix64 finaliser), so linear probing stays short.
  std::uint64_t h = (std::uint64_t{t.s} << 32) ^ (std::uint64_t{t.p} << 16) ^ t.o;
  h ^= std::uint64_t{t.p} * 0x9e3779b97f4a7c15ull;
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return static_cast<std::size_t>(h);
}

std::size_t hash_of_pair(TermId s, TermId p) {
  std::uint64_t h = (std::uint64_t{s} << 32) ^ p;
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  return static_cast<std::size_t>(h);
}

}  // namespace

std::size_t TripleIndex::find_pair(TermId s, TermId p) const {
  const std::size_t mask = pairs_.size() - 1;
  for (std::size_t i = hash_of_pair(s, p) & mask;; i = (i + 1) & mask) {
    const Pair& e = pairs_[i];
    if (e.s == kAnyTerm || (e.s == s && e.p == p)) return i;
  }
}

const TripleIndex::Pair* TripleIndex::pair(TermId s, TermId p) const {
  if (pairs_.empty()) return nullptr;
  const Pair& e = pairs_[find_pair(s, p)];
  return e.s == kAnyTerm ? nullptr : &e;
}

TripleIndex::Pair& TripleIndex::pair_entry(TermId s, TermId p) {
  if ((used_pairs_ + 1) * 2 > pairs_.size()) grow_pairs();
  Pair& e = pairs_[find_pair(s, p)];
  if (e.s == kAnyTerm) {
    e = Pair{s, p, kNoRow, 0};
    ++used_pairs_;
  }
  return e;
}

void TripleIndex::grow_pairs() {
  // Entries with no live row are dropped: their removed rows need no list.
  std::vector<Pair> old = std::move(pairs_);
  std::size_t live = 0;
  for (const Pair& e : old) live += e.s != kAnyTerm && e.count != 0;
  std::size_t capacity = 16;
  while (capacity < (live + 1) * 4) capacity *= 2;
  pairs_.assign(capacity, Pair{});
  used_pairs_ = live;
  for (const Pair& e : old) {
    if (e.s != kAnyTerm && e.count != 0) pairs_[find_pair(e.s, e.p)] = e;
  }
}

std::size_t TripleIndex::find_slot(const Triple& t) const {
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = hash_of(t) & mask;
  std::size_t first_tombstone = slots_.size();
  for (;;) {
    const RowId id = slots_[i];
    if (id == kNoRow) return first_tombstone < slots_.size() ? first_tombstone : i;
    if (id == kTombstone) {
      if (first_tombstone == slots_.size()) first_tombstone = i;
    } else {
      const Row& r = row(id);
      if (r.s == t.s && r.p == t.p && r.o == t.o) return i;
    }
    i = (i + 1) & mask;
  }
}

void TripleIndex::grow_hash() {
  std::size_t capacity = slots_.empty() ? 16 : slots_.size();
  // Grow only when live rows fill half; otherwise rehashing just clears tombstones.
  while (size_ * 2 >= capacity) capacity *= 2;
  slots_.assign(capacity, kNoRow);
  used_slots_ = 0;
  const std::size_t mask = capacity - 1;
  for (RowId id = 0; id < row_count_; ++id) {
    const Row& r = row(id);
    if (r.s == kAnyTerm) continue;
    std::size_t i = hash_of(Triple{r.s, r.p, r.o}) & mask;
    while (slots_[i] != kNoRow) i = (i + 1) & mask;
    slots_[i] = id;
    ++used_slots_;
  }
}

void TripleIndex::link(RowId id) {
  Row& r = row(id);
  const Triple t{r.s, r.p, r.o};
  for (int pos = 0; pos < 3; ++pos) {
    const TermId bound = position(t, pos);
    std::vector<RowId>& heads = heads_for(pos, bound);
    const TermId term = bound & ~kLiteralIdBit;
    if (term >= heads.size()) heads.resize(std::size_t{term} + term / 4 + 16, kNoRow);
    r.next[pos] = heads[term];
    heads[term] = id;
  }
  if (paired(t.s)) link_pair(id);
}

void TripleIndex::link_pair(RowId id) {
  const Row& r = row(id);
  Pair& entry = pair_entry(r.s, r.p);
  if (id >= pair_next_.size()) pair_next_.resize(std::size_t{id} + id / 2 + 64, kNoRow);
  pair_next_[id] = entry.head;
  entry.head = id;
  ++entry.count;
}

void TripleIndex::pair_subject(TermId s) {
  if (s >= paired_.size()) paired_.resize(std::size_t{s} + s / 4 + 16, 0);
  paired_[s] = 1;
  for (RowId id = first_row(0, s); id != kNoRow; id = row(id).next[0]) {
    if (row(id).s == s) link_pair(id);  // removed rows (s == kAnyTerm) stay out
  }
}

bool TripleIndex::insert(const Triple& t) {
  FB_CHECK(t.s != kAnyTerm && t.p != kAnyTerm && t.o != kAnyTerm);
  FB_CHECK(!is_literal_id(t.s) && !is_literal_id(t.p));
  // Linear probing over 4-byte slots stays within a cache line or two up to 80 % load.
  if ((used_slots_ + 1) * 5 > slots_.size() * 4) grow_hash();
  const std::size_t slot = find_slot(t);
  if (slots_[slot] != kNoRow && slots_[slot] != kTombstone) return false;
  FB_CHECK(row_count_ < kTombstone);
  if ((row_count_ >> kPageBits) == pages_.size()) {
    pages_.push_back(std::make_unique<Row[]>(kPageSize));
  }
  const RowId id = row_count_++;
  row(id) = Row{t.s, t.p, t.o, {kNoRow, kNoRow, kNoRow}};
  link(id);
  if (slots_[slot] == kNoRow) ++used_slots_;
  slots_[slot] = id;
  ++size_;
  for (int pos = 0; pos < 2; ++pos) {
    const TermId term = position(t, pos);
    if (term >= counts_[pos].size()) counts_[pos].resize(std::size_t{term} + term / 4 + 16, 0);
    ++counts_[pos][term];
  }
  if (!paired(t.s) && count(0, t.s) > kShortList) pair_subject(t.s);
  return true;
}

bool TripleIndex::erase(const Triple& t) {
  if (slots_.empty()) return false;
  const std::size_t slot = find_slot(t);
  const RowId id = slots_[slot];
  if (id == kNoRow || id == kTombstone) return false;
  row(id).s = kAnyTerm;
  slots_[slot] = kTombstone;
  --size_;
  --counts_[0][t.s];
  --counts_[1][t.p];
  if (paired(t.s)) --pairs_[find_pair(t.s, t.p)].count;
  if (row_count_ >= 1024 && size_ * 2 < row_count_) compact();
  return true;
}

bool TripleIndex::contains(const Triple& t) const {
  if (slots_.empty()) return false;
  // A subject with no live row (a tick that left the window, whose removed rows are still
  // linked), or an object no row has (a tree node class in the live graph): no probe.
  const std::size_t rows = count(0, t.s);
  if (rows == 0 || first_row(2, t.o) == kNoRow) return false;
  // In a large index a subject with few triples answers from its list: its rows were just read
  // by the join asking (the same subject's other atoms), where a hash probe is a cache miss or
  // two. A small index's hash stays in cache and wins (docs/kb.md: with the hash alone the
  // diagnoser's ticks were 12 % cheaper and materialising 4 MB of telemetry 37 % dearer).
  if (rows <= kShortList && slots_.size() > kCachedSlots) {
    for (RowId id = first_row(0, t.s); id != kNoRow;) {
      const Row& r = row(id);
      if (r.s == t.s && r.p == t.p && r.o == t.o) return true;
      id = r.next[0];
    }
    return false;
  }
  const RowId slot = slots_[find_slot(t)];
  return slot != kNoRow && slot != kTombstone;
}

void TripleIndex::compact() {
  RowId kept = 0;
  for (RowId id = 0; id < row_count_; ++id) {
    const Row& r = row(id);
    if (r.s != kAnyTerm) row(kept++) = r;
  }
  row_count_ = kept;
  pages_.resize((std::size_t{kept} + kPageSize - 1) >> kPageBits);
  for (auto& heads : heads_) heads.assign(heads.size(), kNoRow);
  literal_heads_.assign(literal_heads_.size(), kNoRow);
  pairs_.assign(pairs_.size(), Pair{});
  used_pairs_ = 0;
  std::fill(paired_.begin(), paired_.end(), 0);
  for (RowId id = 0; id < row_count_; ++id) {
    const TermId s = row(id).s;
    if (count(0, s) > kShortList) {  // was paired: its count passed the mark
      if (s >= paired_.size()) paired_.resize(std::size_t{s} + s / 4 + 16, 0);
      paired_[s] = 1;
    }
  }
  for (RowId id = 0; id < row_count_; ++id) link(id);
  grow_hash();
}

TripleIndex::RowId TripleIndex::first_row(int pos, TermId term) const {
  const std::vector<RowId>& heads = heads_for(pos, term);
  const TermId index = term & ~kLiteralIdBit;
  return index < heads.size() ? heads[index] : kNoRow;
}

bool TripleIndex::list_at_most(int pos, TermId term, std::size_t n) const {
  RowId id = first_row(pos, term);
  for (std::size_t k = 0; k < n && id != kNoRow; ++k) id = row(id).next[pos];
  return id == kNoRow;
}

int TripleIndex::walk_position(const TriplePattern& pattern) const {
  // With two positions bound, walk the shorter of their lists: (?, subClassOf, Motor) must not
  // walk every (x, type, Motor) row. Subject and predicate counts are kept; an object's list is
  // measured by walking it up to the other's count.
  const bool s_bound = pattern.s != kAnyTerm, p_bound = pattern.p != kAnyTerm;
  const bool o_bound = pattern.o != kAnyTerm;
  if (s_bound && o_bound) return list_at_most(2, pattern.o, count(0, pattern.s)) ? 2 : 0;
  if (s_bound && p_bound) {
    if (paired(pattern.s)) return kPairList;
    return count(0, pattern.s) <= count(1, pattern.p) ? 0 : 1;
  }
  if (p_bound && o_bound) return list_at_most(2, pattern.o, count(1, pattern.p)) ? 2 : 1;
  return s_bound ? 0 : o_bound ? 2 : p_bound ? 1 : -1;
}

std::size_t TripleIndex::walk_bound(const TriplePattern& pattern) const {
  std::size_t bound = size_;
  if (pattern.s != kAnyTerm) bound = std::min(bound, count(0, pattern.s));
  if (pattern.p != kAnyTerm) bound = std::min(bound, count(1, pattern.p));
  if (pattern.s != kAnyTerm && pattern.p != kAnyTerm && paired(pattern.s)) {
    const Pair* entry = pair(pattern.s, pattern.p);
    bound = std::min<std::size_t>(bound, entry == nullptr ? 0 : entry->count);
  }
  return bound;
}

void TripleIndex::for_each(const TriplePattern& pattern,
                           const std::function<void(const Triple&)>& visit) const {
  visit_matches(pattern, visit);
}

bool TripleIndex::any(const TriplePattern& pattern) const {
  if (pattern.s != kAnyTerm && pattern.p != kAnyTerm && pattern.o != kAnyTerm) {
    return contains(pattern);
  }
  // A bound subject or predicate alone: its count answers without walking removed rows.
  if (pattern.o == kAnyTerm && (pattern.s == kAnyTerm) != (pattern.p == kAnyTerm)) {
    return pattern.s != kAnyTerm ? count(0, pattern.s) != 0 : count(1, pattern.p) != 0;
  }
  if (pattern.o == kAnyTerm && pattern.p != kAnyTerm && paired(pattern.s)) {
    const Pair* entry = pair(pattern.s, pattern.p);
    return entry != nullptr && entry->count != 0;
  }
  const int pos = walk_position(pattern);
  if (pos < 0) return size_ != 0;
  for (RowId id = first_row(pattern, pos); id != kNoRow;) {
    const Row& r = row(id);
    if (row_matches(pattern, r)) return true;
    id = r.next[pos];
  }
  return false;
}

TripleIndex::TripleIndex(const TripleIndex& other)
    : row_count_(other.row_count_),
      size_(other.size_),
      slots_(other.slots_),
      used_slots_(other.used_slots_),
      heads_(other.heads_),
      literal_heads_(other.literal_heads_),
      counts_(other.counts_),
      pairs_(other.pairs_),
      used_pairs_(other.used_pairs_),
      paired_(other.paired_),
      pair_next_(other.pair_next_) {
  pages_.reserve(other.pages_.size());
  for (const auto& page : other.pages_) {
    auto copy = std::make_unique<Row[]>(kPageSize);
    std::copy(page.get(), page.get() + kPageSize, copy.get());
    pages_.push_back(std::move(copy));
  }
}

TripleIndex& TripleIndex::operator=(const TripleIndex& other) {
  if (this != &other) *this = TripleIndex(other);
  return *this;
}

void TripleIndex::reset() {
  // A removed row no longer names its subject, whose list head would stay set.
  if (size_ != row_count_) {
    clear();
    return;
  }
  for (RowId id = 0; id < row_count_; ++id) {
    const Row& r = row(id);
    const Triple t{r.s, r.p, r.o};
    for (int pos = 0; pos < 3; ++pos) {
      const TermId bound = position(t, pos);
      heads_for(pos, bound)[bound & ~kLiteralIdBit] = kNoRow;
    }
    counts_[0][t.s] = 0;
    counts_[1][t.p] = 0;
    if (t.s < paired_.size()) paired_[t.s] = 0;
  }
  std::fill(slots_.begin(), slots_.end(), kNoRow);
  std::fill(pairs_.begin(), pairs_.end(), Pair{});
  used_pairs_ = 0;
  row_count_ = 0;
  size_ = 0;
  used_slots_ = 0;
}

void TripleIndex::clear() {
  pages_.clear();
  row_count_ = 0;
  size_ = 0;
  slots_.clear();
  used_slots_ = 0;
  for (auto& heads : heads_) heads.clear();
  literal_heads_.clear();
  for (auto& counts : counts_) counts.clear();
  pairs_.clear();
  used_pairs_ = 0;
  paired_.clear();
  pair_next_.clear();
}

std::size_t TripleIndex::memory_bytes() const {
  std::size_t bytes = pages_.size() * kPageSize * sizeof(Row) + slots_.capacity() * sizeof(RowId);
  for (const auto& heads : heads_) bytes += heads.capacity() * sizeof(RowId);
  for (const auto& counts : counts_) bytes += counts.capacity() * sizeof(std::uint32_t);
  bytes +=
      pairs_.capacity() * sizeof(Pair) + paired_.capacity() + pair_next_.capacity() * sizeof(RowId);
  return bytes + literal_heads_.capacity() * sizeof(RowId);
}

}  // namespace faultbench::kb
