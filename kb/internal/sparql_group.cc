#include "kb/internal/sparql_group.h"

#include <algorithm>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "kb/internal/term_order.h"
#include "kb/xsd_number.h"

namespace faultbench::kb::internal {

namespace {

struct IdsHash {
  std::size_t operator()(const std::vector<TermId>& ids) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (TermId id : ids) h = (h ^ id) * 0x100000001b3ull;
    return static_cast<std::size_t>(h);
  }
};

Term integer(std::size_t n) { return Term::literal(std::to_string(n), kXsdInteger); }

class Aggregator {
 public:
  Aggregator(FilterFallback& fallback, QueryTerms& terms)
      : fallback_(fallback), terms_(terms), order_(terms) {}

  // The value of `a` over the solutions `rows` of one group; nullopt for an error.
  std::optional<Term> value(const Aggregate& a, const std::vector<const TermId*>& rows,
                            std::size_t width) {
    if (a.argument < 0) {  // COUNT(*): the solutions, or the distinct ones
      if (!a.distinct) return integer(rows.size());
      std::unordered_set<std::vector<TermId>, IdsHash> seen;
      for (const TermId* r : rows) seen.emplace(r, r + width);
      return integer(seen.size());
    }
    // The argument's values; COUNT and SAMPLE pass over errors, the others are errors with one.
    std::vector<TermId> values;
    for (const TermId* r : rows) {
      const std::optional<Term> v = fallback_.value(a.argument, r);
      if (v) {
        values.push_back(terms_.id(*v));
      } else if (a.kind != Aggregate::Kind::kCount && a.kind != Aggregate::Kind::kSample) {
        return std::nullopt;
      }
    }
    if (a.distinct) {
      std::unordered_set<TermId> seen;
      values.erase(std::remove_if(values.begin(), values.end(),
                                  [&seen](TermId id) { return !seen.insert(id).second; }),
                   values.end());
    }
    switch (a.kind) {
      case Aggregate::Kind::kCount:
        return integer(values.size());
      case Aggregate::Kind::kSum:
        return sum(values);
      case Aggregate::Kind::kAvg: {
        if (values.empty()) return integer(0);
        const std::optional<Term> total = sum(values);
        if (!total) return std::nullopt;
        return fallback_.arithmetic('/', *total, integer(values.size()));
      }
      case Aggregate::Kind::kMin:
      case Aggregate::Kind::kMax: {
        if (values.empty()) return std::nullopt;
        const bool min = a.kind == Aggregate::Kind::kMin;
        TermId best = values[0];
        for (TermId id : values) {
          const int c = order_.compare(id, best);
          if (min ? c < 0 : c > 0) best = id;
        }
        return terms_.term(best);
      }
      case Aggregate::Kind::kSample:
        if (values.empty()) return std::nullopt;
        return terms_.term(values[0]);
      case Aggregate::Kind::kGroupConcat: {
        // The lexical forms of string literals joined (section 18.5.1.7); a simple literal.
        std::string out;
        for (std::size_t i = 0; i < values.size(); ++i) {
          const Term& t = terms_.term(values[i]);
          if (!t.is_literal()) return std::nullopt;
          if (i > 0) out += a.separator;
          out += t.value;
        }
        return Term::literal(out);
      }
    }
    return std::nullopt;
  }

 private:
  // XPath's op:numeric-add over the values, 0 for none; an error for a value that is no number.
  std::optional<Term> sum(const std::vector<TermId>& values) {
    std::optional<Term> total = integer(0);
    for (TermId id : values) {
      const Term& t = terms_.term(id);
      if (!t.is_literal() || !parse_xsd_number(t.value, t.datatype)) return std::nullopt;
      total = fallback_.arithmetic('+', *total, t);
      if (!total) return std::nullopt;
    }
    return total;
  }

  FilterFallback& fallback_;
  QueryTerms& terms_;
  TermOrder order_;
};

}  // namespace

Solutions group_solutions(const Query& query, const Solutions& in, FilterFallback& fallback,
                          QueryTerms& terms) {
  // Each solution's key, and the groups in the order they first appear.
  std::unordered_map<std::vector<TermId>, std::size_t, IdsHash> index;
  std::vector<std::vector<TermId>> keys;
  std::vector<std::vector<const TermId*>> members;
  if (query.group_by.empty()) {  // one group, even of no solution
    keys.emplace_back();
    members.emplace_back();
  }
  for (std::size_t i = 0; i < in.rows; ++i) {
    const TermId* row = in.cells.data() + i * in.width;
    std::vector<TermId> key;
    key.reserve(query.group_by.size());
    for (const GroupKey& k : query.group_by) {
      if (k.expression < 0) {
        key.push_back(row[k.variable]);
      } else {
        const std::optional<Term> v = fallback.value(k.expression, row);
        key.push_back(v ? terms.id(*v) : kAnyTerm);  // an error groups as unbound
      }
    }
    const auto [it, fresh] = index.try_emplace(key, keys.size());
    if (fresh && !query.group_by.empty()) {
      keys.push_back(key);
      members.emplace_back();
    }
    members[query.group_by.empty() ? 0 : it->second].push_back(row);
  }
  Solutions out{in.width, 0, {}};
  Aggregator aggregator(fallback, terms);
  std::vector<TermId> row(in.width);
  for (std::size_t g = 0; g < keys.size(); ++g) {
    std::fill(row.begin(), row.end(), kAnyTerm);
    for (std::size_t k = 0; k < query.group_by.size(); ++k) {
      if (query.group_by[k].variable >= 0) row[query.group_by[k].variable] = keys[g][k];
    }
    for (const Aggregate& a : query.aggregates) {
      const std::optional<Term> v = aggregator.value(a, members[g], in.width);
      row[a.column] = v ? terms.id(*v) : kAnyTerm;
    }
    const bool kept = std::all_of(query.having.begin(), query.having.end(), [&](int condition) {
      return fallback.evaluate(condition, row.data()) == Truth::kTrue;
    });
    if (!kept) continue;
    out.cells.insert(out.cells.end(), row.begin(), row.end());
    ++out.rows;
  }
  return out;
}

}  // namespace faultbench::kb::internal
