#pragma once
// The lexical spaces of the OWL 2 RL datatypes that are not numbers or booleans (OWL 2 Profiles,
// section 4.2; OWL 2 Structural Specification, section 4): what dt-not-type needs to call a
// literal ill-typed. The numbers and booleans are read by kb/xsd_number.h and kb/term.h.
//
// Checked: xsd:string and the types derived from it (normalizedString, token, language, Name,
// NCName, NMTOKEN), xsd:hexBinary, xsd:base64Binary, xsd:dateTime, xsd:dateTimeStamp,
// rdf:PlainLiteral and rdf:XMLLiteral. Every string is an xsd:anyURI and an rdfs:Literal (XSD
// 1.1 puts no constraint on anyURI's lexical space), and other datatypes are not OWL 2 RL's:
// no literal of them is ill-typed here.

#include <string_view>

namespace faultbench::kb::internal {

// Whether `lexical` is in the lexical space of `datatype` (an IRI); true for a datatype this
// file does not check. No whitespace is collapsed first: an RDF literal's lexical form is the
// form itself, so " ab" is no xsd:hexBinary, as " 1" is no xsd:integer.
bool in_lexical_space(std::string_view lexical, std::string_view datatype);

}  // namespace faultbench::kb::internal
