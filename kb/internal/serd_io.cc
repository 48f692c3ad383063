#include "kb/internal/serd_io.h"

#include <serd/serd.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

#include "base/error.h"
#include "base/utf8.h"

namespace faultbench::kb::internal {

namespace {

const uint8_t* serd_bytes(const std::string& s) {
  return reinterpret_cast<const uint8_t*>(s.c_str());
}

std::string text_of(const SerdNode& node) {
  return std::string(reinterpret_cast<const char*>(node.buf), node.n_bytes);
}

// The state of one parse: the prefixes and base seen so far, where the triples go, and the
// first error, which Serd reports through a callback.
struct SerdReadContext {
  SerdEnv* env = nullptr;
  TripleSink* sink = nullptr;
  std::string error;       // "line:column: message", empty while none
  std::string sink_error;  // a fault our statement sink found; Serd then reports where
};

// A URI or CURIE node as a full IRI, resolved against the base and prefixes.
bool expand_iri(const SerdReadContext& ctx, const SerdNode& node, std::string* iri) {
  SerdNode expanded = serd_env_expand_node(ctx.env, &node);
  if (expanded.buf == nullptr) return false;
  *iri = text_of(expanded);
  serd_node_free(&expanded);
  return true;
}

// Whether a node's text is valid UTF-8 without NUL; sets ctx.sink_error when not. Serd passes
// an escape such as \uD800, a lone surrogate, through as bytes that encode no character, which
// nothing after the reader (JSON, Raptor, Rasqal) can take.
bool valid_text(SerdReadContext& ctx, const std::string& text, const char* what) {
  const std::optional<std::size_t> bad = base::first_invalid_utf8(text);
  if (!bad) return true;
  // What comes before the fault: about its last 40 bytes, cut where a character starts.
  std::size_t from = *bad > 40 ? *bad - 40 : 0;
  while (from > 0 && (static_cast<unsigned char>(text[from]) & 0xC0) == 0x80) --from;
  ctx.sink_error = std::string(what) + " '" + text.substr(from, *bad - from) +
                   "...' holds a character that is not valid UTF-8 (a NUL, or a surrogate such "
                   "as \\uD800 escaped alone, encodes no character)";
  return false;
}

// The store id of a subject, predicate or object node; 0 with ctx.error set when it is invalid.
TermId node_id(SerdReadContext& ctx, const SerdNode& node, const SerdNode* datatype,
               const SerdNode* lang) {
  if (!valid_text(ctx, text_of(node), node.type == SERD_LITERAL ? "literal" : "name")) {
    return kAnyTerm;
  }
  switch (node.type) {
    case SERD_BLANK:
      return ctx.sink->blank(text_of(node));
    case SERD_URI:
    case SERD_CURIE: {
      std::string iri;
      if (!expand_iri(ctx, node, &iri)) {
        ctx.sink_error = "undefined prefix or bad IRI in '" + text_of(node) + "'";
        return kAnyTerm;
      }
      return ctx.sink->term(Term::iri(iri));
    }
    case SERD_LITERAL: {
      if (lang != nullptr && lang->buf != nullptr) {
        return ctx.sink->term(Term::lang_literal(text_of(node), text_of(*lang)));
      }
      std::string datatype_iri = kXsdString;
      if (datatype != nullptr && datatype->buf != nullptr &&
          !expand_iri(ctx, *datatype, &datatype_iri)) {
        ctx.sink_error = "undefined prefix or bad IRI in datatype '" + text_of(*datatype) + "'";
        return kAnyTerm;
      }
      return ctx.sink->term(Term::literal(text_of(node), datatype_iri));
    }
    case SERD_NOTHING:
      break;
  }
  ctx.sink_error = "empty node";
  return kAnyTerm;
}

SerdStatus on_base(void* handle, const SerdNode* uri) {
  return serd_env_set_base_uri(static_cast<SerdReadContext*>(handle)->env, uri);
}

SerdStatus on_prefix(void* handle, const SerdNode* name, const SerdNode* uri) {
  return serd_env_set_prefix(static_cast<SerdReadContext*>(handle)->env, name, uri);
}

SerdStatus on_statement(void* handle, SerdStatementFlags /*flags*/, const SerdNode* /*graph*/,
                        const SerdNode* subject, const SerdNode* predicate, const SerdNode* object,
                        const SerdNode* datatype, const SerdNode* lang) {
  auto& ctx = *static_cast<SerdReadContext*>(handle);
  // No exception may cross Serd's C frames: failures become a status and ctx.error.
  try {
    const TermId s = node_id(ctx, *subject, nullptr, nullptr);
    const TermId p = s == kAnyTerm ? kAnyTerm : node_id(ctx, *predicate, nullptr, nullptr);
    const TermId o = p == kAnyTerm ? kAnyTerm : node_id(ctx, *object, datatype, lang);
    if (o == kAnyTerm) return SERD_ERR_BAD_SYNTAX;
    ctx.sink->add(s, p, o);
    return SERD_SUCCESS;
  } catch (const std::exception& e) {
    ctx.sink_error = e.what();
    return SERD_ERR_INTERNAL;
  }
}

SerdStatus on_error(void* handle, const SerdError* error) {
  auto& ctx = *static_cast<SerdReadContext*>(handle);
  if (!ctx.error.empty()) return SERD_SUCCESS;  // the first error is the one to report
  char message[512];
  va_list args;
  va_copy(args, *error->args);
  std::vsnprintf(message, sizeof message, error->fmt, args);
  va_end(args);
  std::string text = ctx.sink_error.empty() ? std::string(message) : ctx.sink_error;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  ctx.error = std::to_string(error->line) + ":" + std::to_string(error->col) + ": " + text;
  return SERD_SUCCESS;
}

using EnvPtr = std::unique_ptr<SerdEnv, decltype(&serd_env_free)>;
using ReaderPtr = std::unique_ptr<SerdReader, decltype(&serd_reader_free)>;
using WriterPtr = std::unique_ptr<SerdWriter, decltype(&serd_writer_free)>;

size_t append_to_string(const void* buf, size_t len, void* stream) {
  static_cast<std::string*>(stream)->append(static_cast<const char*>(buf), len);
  return len;
}

}  // namespace

namespace {

// Feeds Serd one byte at a time and counts them, to find where a statement was rejected.
struct ByteSource {
  std::string_view text;
  std::size_t consumed = 0;
};

size_t read_bytes(void* buf, size_t size, size_t count, void* stream) {
  auto& source = *static_cast<ByteSource*>(stream);
  const std::size_t n = std::min(size * count, source.text.size() - source.consumed);
  std::memcpy(buf, source.text.data() + source.consumed, n);
  source.consumed += n;
  return n;
}

int no_stream_error(void* /*stream*/) { return 0; }

// Where Turtle `text` first nests collections and blank nodes deeper than kMaxTurtleNesting,
// skipping comments, IRIs and strings; nullopt when it never does.
std::optional<std::size_t> too_deep(std::string_view text) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\') {
      ++i;  // a local name's escape, `ex:a\#b`: no comment starts there
    } else if (c == '#' || c == '<') {
      i = text.find(c == '#' ? '\n' : '>', i);
      if (i == std::string_view::npos) break;
    } else if (c == '"' || c == '\'') {
      const std::string_view quote =
          text.substr(i, 3) == std::string(3, c) ? text.substr(i, 3) : text.substr(i, 1);
      std::size_t j = i + quote.size();
      while (j < text.size() && text.substr(j, quote.size()) != quote) j += text[j] == '\\' ? 2 : 1;
      i = j + quote.size() - 1;
    } else if (c == '(' || c == '[') {
      if (++depth > kMaxTurtleNesting) return i;
    } else if (c == ')' || c == ']') {
      --depth;
    }
  }
  return std::nullopt;
}

// Parses `text` into `sink`, from a string, or byte by byte through `bytes_read` when given.
SerdReadContext parse(std::string_view text, bool ntriples, const std::string& base_iri,
                      TripleSink& sink, SerdStatus* status, ByteSource* bytes_read) {
  const SerdNode base = serd_node_from_string(SERD_URI, serd_bytes(base_iri));
  EnvPtr env(serd_env_new(&base), &serd_env_free);
  SerdReadContext ctx{env.get(), &sink, {}, {}};
  ReaderPtr reader(serd_reader_new(ntriples ? SERD_NTRIPLES : SERD_TURTLE, &ctx, nullptr, &on_base,
                                   &on_prefix, &on_statement, nullptr),
                   &serd_reader_free);
  serd_reader_set_strict(reader.get(), true);
  serd_reader_set_error_sink(reader.get(), &on_error, &ctx);
  if (bytes_read != nullptr) {
    *status = serd_reader_read_source(reader.get(), &read_bytes, &no_stream_error, bytes_read,
                                      nullptr, 1);
  } else {
    const std::string owned(text);  // Serd reads a NUL-terminated string
    *status = serd_reader_read_string(reader.get(), serd_bytes(owned));
  }
  ctx.env = nullptr;  // the environment dies here
  return ctx;
}

}  // namespace

void serd_read(std::string_view text, bool ntriples, const std::string& source,
               const std::string& base_iri, TripleSink& sink) {
  // An empty document has no triples. Serd 0.30 reads past the terminator of an empty string
  // and reports whatever follows ("1:7: bad verb", an invalid UTF-8 byte): the W3C suites'
  // empty data files showed it in a process that had read other files before.
  if (text.empty()) return;
  if (!ntriples) {
    if (const std::optional<std::size_t> at = too_deep(text)) {
      throw base::InputError(source + ":" + base::line_and_column(text, *at) +
                             ": collections and blank nodes nested deeper than " +
                             std::to_string(kMaxTurtleNesting) + " levels");
    }
  }
  SerdStatus status = SERD_SUCCESS;
  const SerdReadContext ctx = parse(text, ntriples, base_iri, sink, &status, nullptr);
  if (!ctx.error.empty()) throw base::InputError(source + ":" + ctx.error);
  if (!ctx.sink_error.empty()) {
    // Serd does not say where a statement our sink refused (an undefined prefix) was; parse
    // again, into a scratch store, counting the bytes it takes to get there.
    Store scratch;
    TripleSink scratch_sink(scratch, Graph::kAsserted);
    ByteSource counted{text, 0};
    parse(text, ntriples, base_iri, scratch_sink, &status, &counted);
    const std::string_view before = text.substr(0, counted.consumed);
    const auto line = 1 + std::count(before.begin(), before.end(), '\n');
    throw base::InputError(source + ":" + std::to_string(line) + ": " + ctx.sink_error);
  }
  if (status > SERD_FAILURE) {
    throw base::InputError(source + ": " + reinterpret_cast<const char*>(serd_strerror(status)));
  }
}

std::string serd_write(const Store& store, Graph graph, bool ntriples,
                       const std::vector<Prefix>& prefixes) {
  EnvPtr env(serd_env_new(nullptr), &serd_env_free);
  std::string out;
  const auto style =
      ntriples ? SerdStyle{} : static_cast<SerdStyle>(SERD_STYLE_ABBREVIATED | SERD_STYLE_CURIED);
  WriterPtr writer(serd_writer_new(ntriples ? SERD_NTRIPLES : SERD_TURTLE, style, env.get(),
                                   nullptr, &append_to_string, &out),
                   &serd_writer_free);
  if (!ntriples) {
    for (const Prefix& prefix : prefixes) {
      const SerdNode name = serd_node_from_string(SERD_LITERAL, serd_bytes(prefix.name));
      const SerdNode iri = serd_node_from_string(SERD_URI, serd_bytes(prefix.iri));
      serd_writer_set_prefix(writer.get(), &name, &iri);
    }
  }
  const Dictionary& dictionary = store.dictionary();
  const auto node_of = [](const Term& term) {
    const SerdType type = term.is_iri() ? SERD_URI : term.is_blank() ? SERD_BLANK : SERD_LITERAL;
    return serd_node_from_string(type, serd_bytes(term.value));
  };
  // triples() is sorted by subject id, so each subject's statements come together.
  for (const Triple& t : store.triples(graph)) {
    const Term& s = dictionary.term(t.s);
    const Term& p = dictionary.term(t.p);
    const Term& o = dictionary.term(t.o);
    const SerdNode sn = node_of(s);
    const SerdNode pn = node_of(p);
    const SerdNode on = node_of(o);
    SerdNode datatype = SERD_NODE_NULL;
    SerdNode lang = SERD_NODE_NULL;
    if (o.is_literal() && !o.language.empty()) {
      lang = serd_node_from_string(SERD_LITERAL, serd_bytes(o.language));
    } else if (o.is_literal() && o.datatype != kXsdString) {
      datatype = serd_node_from_string(SERD_URI, serd_bytes(o.datatype));
    }
    serd_writer_write_statement(writer.get(), 0, nullptr, &sn, &pn, &on,
                                datatype.buf ? &datatype : nullptr, lang.buf ? &lang : nullptr);
  }
  serd_writer_finish(writer.get());
  return out;
}

}  // namespace faultbench::kb::internal
