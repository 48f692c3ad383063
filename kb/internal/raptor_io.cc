#include "kb/internal/raptor_io.h"

#include <raptor2/raptor2.h>

#include <algorithm>
#include <memory>
#include <string>

#include "base/error.h"

namespace faultbench::kb::internal {

namespace {

const unsigned char* raptor_bytes(const std::string& s) {
  return reinterpret_cast<const unsigned char*>(s.c_str());
}

std::string text_of(const unsigned char* s, std::size_t n) {
  return std::string(reinterpret_cast<const char*>(s), n);
}

std::string uri_text(raptor_uri* uri) {
  std::size_t n = 0;
  const unsigned char* s = raptor_uri_as_counted_string(uri, &n);
  return text_of(s, n);
}

using WorldPtr = std::unique_ptr<raptor_world, decltype(&raptor_free_world)>;
using ParserPtr = std::unique_ptr<raptor_parser, decltype(&raptor_free_parser)>;
using UriPtr = std::unique_ptr<raptor_uri, decltype(&raptor_free_uri)>;
using SerializerPtr = std::unique_ptr<raptor_serializer, decltype(&raptor_free_serializer)>;

// One parse's destination and its first error (Raptor reports errors through a callback).
struct RaptorReadContext {
  TripleSink* sink = nullptr;
  raptor_parser* parser = nullptr;
  std::string error;  // "line: message", empty while none
  // What the parser has been fed so far: where an error is when Raptor knows no line
  // (libxml2's "Document is empty", a statement our sink refused).
  std::string_view fed;
};

// The line Raptor is at or, when it says none, the line of the last character fed to it that is
// not a line end (1 for an empty document).
int current_line(const RaptorReadContext& ctx, raptor_locator* locator) {
  if (locator == nullptr && ctx.parser != nullptr) locator = raptor_parser_get_locator(ctx.parser);
  const int line = locator != nullptr ? raptor_locator_line(locator) : 0;
  if (line > 0) return line;
  std::string_view text = ctx.fed;
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  return 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TermId term_id(RaptorReadContext& ctx, const raptor_term* term) {
  switch (term->type) {
    case RAPTOR_TERM_TYPE_URI:
      return ctx.sink->term(Term::iri(uri_text(term->value.uri)));
    case RAPTOR_TERM_TYPE_BLANK:
      return ctx.sink->blank(text_of(term->value.blank.string, term->value.blank.string_len));
    case RAPTOR_TERM_TYPE_LITERAL: {
      const auto& literal = term->value.literal;
      std::string lexical = text_of(literal.string, literal.string_len);
      if (literal.language != nullptr && literal.language_len > 0) {
        return ctx.sink->term(Term::lang_literal(std::move(lexical),
                                                 text_of(literal.language, literal.language_len)));
      }
      const std::string datatype = literal.datatype ? uri_text(literal.datatype) : kXsdString;
      return ctx.sink->term(Term::literal(std::move(lexical), datatype));
    }
    case RAPTOR_TERM_TYPE_UNKNOWN:
      break;
  }
  return kAnyTerm;
}

void on_statement(void* user_data, raptor_statement* statement) {
  auto& ctx = *static_cast<RaptorReadContext*>(user_data);
  if (!ctx.error.empty()) return;
  // No exception may cross Raptor's C frames.
  try {
    const TermId s = term_id(ctx, statement->subject);
    const TermId p = term_id(ctx, statement->predicate);
    const TermId o = term_id(ctx, statement->object);
    if (s == kAnyTerm || p == kAnyTerm || o == kAnyTerm) {
      ctx.error =
          std::to_string(current_line(ctx, nullptr)) + ": statement with an unknown term type";
      return;
    }
    ctx.sink->add(s, p, o);
  } catch (const std::exception& e) {
    ctx.error = std::to_string(current_line(ctx, nullptr)) + ": " + e.what();
  }
}

void on_log(void* user_data, raptor_log_message* message) {
  auto& ctx = *static_cast<RaptorReadContext*>(user_data);
  if (message->level < RAPTOR_LOG_LEVEL_ERROR || !ctx.error.empty()) return;
  ctx.error = std::to_string(current_line(ctx, message->locator)) + ": " +
              (message->text ? message->text : "");
}

WorldPtr open_world(RaptorReadContext* ctx) {
  WorldPtr world(raptor_new_world(), &raptor_free_world);
  if (!world || raptor_world_open(world.get()) != 0) throw std::runtime_error("raptor: no world");
  if (ctx != nullptr) raptor_world_set_log_handler(world.get(), ctx, &on_log);
  return world;
}

}  // namespace

void raptor_read(std::string_view text, const std::string& source, const std::string& base_iri,
                 TripleSink& sink) {
  RaptorReadContext ctx{&sink, nullptr, {}, {}};
  WorldPtr world = open_world(&ctx);
  ParserPtr parser(raptor_new_parser(world.get(), "rdfxml"), &raptor_free_parser);
  if (!parser) throw std::runtime_error("raptor: no rdfxml parser");
  ctx.parser = parser.get();
  // Input files are untrusted: no fetches, no local file reads, no external XML entities.
  raptor_parser_set_option(parser.get(), RAPTOR_OPTION_NO_NET, nullptr, 1);
  raptor_parser_set_option(parser.get(), RAPTOR_OPTION_NO_FILE, nullptr, 1);
  raptor_parser_set_option(parser.get(), RAPTOR_OPTION_LOAD_EXTERNAL_ENTITIES, nullptr, 0);
  raptor_parser_set_statement_handler(parser.get(), &ctx, &on_statement);
  UriPtr base(raptor_new_uri(world.get(), raptor_bytes(base_iri)), &raptor_free_uri);
  int failed = raptor_parser_parse_start(parser.get(), base.get());
  // libxml2 refuses one huge push ("Huge input lookup"), so feed the text in pieces.
  constexpr std::size_t kChunk = 64 * 1024;
  for (std::size_t at = 0; failed == 0 && ctx.error.empty();) {
    const std::size_t n = std::min(kChunk, text.size() - at);
    const bool last = at + n == text.size();
    ctx.fed = text.substr(0, at + n);
    failed = raptor_parser_parse_chunk(
        parser.get(), reinterpret_cast<const unsigned char*>(text.data() + at), n, last ? 1 : 0);
    at += n;
    if (last) break;
  }
  if (!ctx.error.empty()) throw base::InputError(source + ":" + ctx.error);
  if (failed != 0) throw base::InputError(source + ": RDF/XML parse failed");
}

std::string raptor_write(const Store& store, Graph graph, const std::vector<Prefix>& prefixes) {
  WorldPtr world = open_world(nullptr);
  SerializerPtr serializer(raptor_new_serializer(world.get(), "rdfxml-abbrev"),
                           &raptor_free_serializer);
  if (!serializer) throw std::runtime_error("raptor: no rdfxml-abbrev serializer");
  void* buffer = nullptr;
  std::size_t length = 0;
  raptor_iostream* stream = raptor_new_iostream_to_string(world.get(), &buffer, &length, nullptr);
  if (stream == nullptr) throw std::runtime_error("raptor: no string stream");
  raptor_serializer_start_to_iostream(serializer.get(), nullptr, stream);
  for (const Prefix& prefix : prefixes) {
    UriPtr iri(raptor_new_uri(world.get(), raptor_bytes(prefix.iri)), &raptor_free_uri);
    raptor_serializer_set_namespace(serializer.get(), iri.get(), raptor_bytes(prefix.name));
  }
  const Dictionary& dictionary = store.dictionary();
  const auto make_term = [&world](const Term& term) -> raptor_term* {
    switch (term.kind) {
      case TermKind::kIri:
        return raptor_new_term_from_uri_string(world.get(), raptor_bytes(term.value));
      case TermKind::kBlank:
        return raptor_new_term_from_blank(world.get(), raptor_bytes(term.value));
      case TermKind::kLiteral:
        break;
    }
    if (!term.language.empty()) {
      return raptor_new_term_from_literal(world.get(), raptor_bytes(term.value), nullptr,
                                          raptor_bytes(term.language));
    }
    UriPtr datatype(raptor_new_uri(world.get(), raptor_bytes(term.datatype)), &raptor_free_uri);
    // A plain literal and an xsd:string are the same term in RDF 1.1; write the shorter form.
    return raptor_new_term_from_literal(world.get(), raptor_bytes(term.value),
                                        term.datatype == kXsdString ? nullptr : datatype.get(),
                                        nullptr);
  };
  for (const Triple& t : store.triples(graph)) {
    raptor_statement* statement = raptor_new_statement_from_nodes(
        world.get(), make_term(dictionary.term(t.s)), make_term(dictionary.term(t.p)),
        make_term(dictionary.term(t.o)), nullptr);
    raptor_serializer_serialize_statement(serializer.get(), statement);
    raptor_free_statement(statement);
  }
  raptor_serializer_serialize_end(serializer.get());
  serializer.reset();
  raptor_free_iostream(stream);  // this completes `buffer`
  std::string out(static_cast<const char*>(buffer), length);
  raptor_free_memory(buffer);
  return out;
}

}  // namespace faultbench::kb::internal
