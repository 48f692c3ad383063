#pragma once
// RDF terms as the store holds them: IRIs, blank nodes and literals. Every literal keeps its
// lexical form and datatype unchanged, so files round-trip exactly; the numeric and boolean XSD
// types can also be read as values.

#include <optional>
#include <string>

namespace faultbench::kb {

// The datatype IRIs the knowledge tier reads as values, and the ones RDF 1.1 assigns itself.
inline constexpr const char* kXsdString = "http://www.w3.org/2001/XMLSchema#string";
inline constexpr const char* kXsdDouble = "http://www.w3.org/2001/XMLSchema#double";
inline constexpr const char* kXsdFloat = "http://www.w3.org/2001/XMLSchema#float";
inline constexpr const char* kXsdDecimal = "http://www.w3.org/2001/XMLSchema#decimal";
inline constexpr const char* kXsdInteger = "http://www.w3.org/2001/XMLSchema#integer";
inline constexpr const char* kXsdBoolean = "http://www.w3.org/2001/XMLSchema#boolean";
inline constexpr const char* kXsdDateTime = "http://www.w3.org/2001/XMLSchema#dateTime";
inline constexpr const char* kRdfLangString =
    "http://www.w3.org/1999/02/22-rdf-syntax-ns#langString";

// The vocabulary IRIs that code writing ontology facts needs.
inline constexpr const char* kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
inline constexpr const char* kOwlNamedIndividual = "http://www.w3.org/2002/07/owl#NamedIndividual";

// What a term is.
enum class TermKind : unsigned char { kIri, kBlank, kLiteral };

// One RDF term. `value` is the IRI, the blank node label (without `_:`) or the lexical form.
struct Term {
  TermKind kind = TermKind::kIri;
  std::string value;
  std::string datatype;  // literals only: the datatype IRI (rdf:langString when tagged)
  std::string language;  // language-tagged literals only: the tag, lower case

  // An IRI term.
  static Term iri(std::string iri);
  // A blank node with the given label (no `_:` prefix).
  static Term blank(std::string label);
  // A typed literal; a literal without a datatype is an xsd:string (RDF 1.1).
  static Term literal(std::string lexical, std::string datatype = kXsdString);
  // A language-tagged literal; tags compare case-insensitively, so they are kept lower case.
  static Term lang_literal(std::string lexical, std::string language);

  bool is_iri() const { return kind == TermKind::kIri; }
  bool is_blank() const { return kind == TermKind::kBlank; }
  bool is_literal() const { return kind == TermKind::kLiteral; }
  bool operator==(const Term&) const = default;
};

// The number a literal of one of XSD's numeric types denotes (xsd:double, float, decimal, integer
// and the types derived from integer; INF, -INF and NaN included), as the nearest double; nullopt
// for other terms or a lexical form that is not valid for its type (kb/xsd_number.h).
std::optional<double> numeric_value(const Term& term);

// The truth value of an xsd:boolean literal ("true", "false", "1", "0"); nullopt otherwise.
std::optional<bool> boolean_value(const Term& term);

// The term in N-Triples notation (`<iri>`, `_:b`, `"x"^^<dt>`, `"x"@en`), for messages and tests.
std::string to_ntriples(const Term& term);

}  // namespace faultbench::kb
