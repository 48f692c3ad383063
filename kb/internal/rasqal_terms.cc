#include "kb/internal/rasqal_terms.h"

#include <cstdlib>
#include <cstring>

#include "base/error.h"

namespace faultbench::kb::internal {

namespace {

// A malloc'd copy of `s`: Rasqal frees the strings it is given with free().
unsigned char* rasqal_copy(const std::string& s) {
  auto* out = static_cast<unsigned char*>(std::malloc(s.size() + 1));
  std::memcpy(out, s.c_str(), s.size() + 1);
  return out;
}

const char* uri_string(raptor_uri* uri) {
  return reinterpret_cast<const char*>(raptor_uri_as_string(uri));
}

}  // namespace

namespace {

// Whether a literal of this kind stands for an RDF term (not a variable, a pattern or a query's
// internal value).
bool names_a_term(rasqal_literal_type type) {
  switch (type) {
    case RASQAL_LITERAL_URI:
    case RASQAL_LITERAL_BLANK:
    case RASQAL_LITERAL_STRING:
    case RASQAL_LITERAL_XSD_STRING:
    case RASQAL_LITERAL_BOOLEAN:
    case RASQAL_LITERAL_INTEGER:
    case RASQAL_LITERAL_FLOAT:
    case RASQAL_LITERAL_DOUBLE:
    case RASQAL_LITERAL_DECIMAL:
    case RASQAL_LITERAL_DATETIME:
    case RASQAL_LITERAL_DATE:
    case RASQAL_LITERAL_UDT:
    case RASQAL_LITERAL_INTEGER_SUBTYPE:
      return true;
    default:
      return false;
  }
}

// A literal of a typed kind: its datatype named or implied by the kind.
raptor_uri* datatype_of(rasqal_literal* l) {
  return l->datatype != nullptr ? l->datatype : rasqal_literal_datatype(l);
}

}  // namespace

Term term_of(rasqal_literal* l) {
  if (!names_a_term(l->type)) unsupported("this kind of constant");
  const auto text = [l] { return std::string(reinterpret_cast<const char*>(l->string)); };
  switch (l->type) {
    case RASQAL_LITERAL_URI:
      return Term::iri(uri_string(l->value.uri));
    case RASQAL_LITERAL_BLANK:
      return Term::blank(text());
    case RASQAL_LITERAL_STRING:
      if (l->language != nullptr) return Term::lang_literal(text(), l->language);
      if (l->datatype != nullptr) return Term::literal(text(), uri_string(l->datatype));
      return Term::literal(text());
    default: {
      raptor_uri* datatype = datatype_of(l);
      if (datatype == nullptr) unsupported("a literal without a datatype");
      return Term::literal(text(), uri_string(datatype));
    }
  }
}

std::optional<Term> value_term(rasqal_literal* l) {
  if (!names_a_term(l->type)) return std::nullopt;
  if (l->type == RASQAL_LITERAL_URI) return term_of(l);
  if (l->string == nullptr) return std::nullopt;
  const bool typed = l->type != RASQAL_LITERAL_BLANK && l->type != RASQAL_LITERAL_STRING;
  if (typed && datatype_of(l) == nullptr) return std::nullopt;
  return term_of(l);
}

rasqal_literal* new_rasqal_literal(rasqal_world* world, const Term& t) {
  raptor_world* raptor = rasqal_world_get_raptor(world);
  const auto bytes = [](const std::string& s) {
    return reinterpret_cast<const unsigned char*>(s.c_str());
  };
  if (t.is_iri()) return rasqal_new_uri_literal(world, raptor_new_uri(raptor, bytes(t.value)));
  if (t.is_blank()) {
    return rasqal_new_simple_literal(world, RASQAL_LITERAL_BLANK, rasqal_copy(t.value));
  }
  const bool plain = t.datatype == kXsdString || t.datatype == kRdfLangString;
  char* language = t.language.empty() ? nullptr : reinterpret_cast<char*>(rasqal_copy(t.language));
  raptor_uri* datatype = plain ? nullptr : raptor_new_uri(raptor, bytes(t.datatype));
  return rasqal_new_string_literal(world, rasqal_copy(t.value), language, datatype, nullptr);
}

}  // namespace faultbench::kb::internal
