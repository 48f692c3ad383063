#pragma once
// The SWRL string built-ins (SWRL submission, section 8.3, after XPath 2.0's fn: string
// functions): Unicode case mapping and folding, code-point positions and regular expressions by
// ICU, the library Unicode itself maintains.

#include <optional>
#include <string>
#include <vector>

#include "kb/rule.h"
#include "kb/term.h"

namespace faultbench::kb::internal {

// XPath's fn:matches: whether `pattern` (ICU's syntax, a superset of XPath's) matches anywhere in
// `text`, with XPath's flags (s, m, i with Unicode case folding, x); nullopt for a bad pattern
// or flag. Compiled patterns are kept per thread. SPARQL's REGEX is this function too.
std::optional<bool> xpath_matches(const std::string& text, const std::string& pattern,
                                  const std::string& flags);

// Whether `op` is one of the string built-ins below.
bool is_string_builtin(Builtin op);

// The value a string function (stringConcat, substring, stringLength, normalizeSpace,
// upperCase, lowerCase, translate, substringBefore, substringAfter, replace) computes from
// `args` (every argument after the first), or nullopt on a type error (a non-string where a
// string belongs, a bad regular expression or flag): the built-in then fails.
std::optional<Term> string_function(Builtin op, const std::vector<const Term*>& args);

// Whether a string test (stringEqualIgnoreCase, contains, containsIgnoreCase, startsWith,
// endsWith, matches) holds for `args` (all its arguments); false on a type error.
bool string_test(Builtin op, const std::vector<const Term*>& args);

}  // namespace faultbench::kb::internal
