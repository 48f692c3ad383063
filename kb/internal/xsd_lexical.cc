#include "kb/internal/xsd_lexical.h"

#include <libxml/parser.h>

#include <memory>
#include <optional>
#include <string>

#include "base/utf8.h"
#include "kb/internal/xsd_datetime.h"

namespace faultbench::kb::internal {

namespace {

constexpr std::string_view kXsdNs = "http://www.w3.org/2001/XMLSchema#";
constexpr std::string_view kRdfNs = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";

// XML 1.0 (fifth edition) section 2.2: the characters a document, and so an xsd:string, holds.
bool is_xml_char(char32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
         (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

// XML 1.0 (fifth edition) section 2.3: NameStartChar and NameChar.
bool is_name_start_char(char32_t c) {
  return c == ':' || (c >= 'A' && c <= 'Z') || c == '_' || (c >= 'a' && c <= 'z') ||
         (c >= 0xC0 && c <= 0xD6) || (c >= 0xD8 && c <= 0xF6) || (c >= 0xF8 && c <= 0x2FF) ||
         (c >= 0x370 && c <= 0x37D) || (c >= 0x37F && c <= 0x1FFF) ||
         (c >= 0x200C && c <= 0x200D) || (c >= 0x2070 && c <= 0x218F) ||
         (c >= 0x2C00 && c <= 0x2FEF) || (c >= 0x3001 && c <= 0xD7FF) ||
         (c >= 0xF900 && c <= 0xFDCF) || (c >= 0xFDF0 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0xEFFFF);
}

bool is_name_char(char32_t c) {
  return is_name_start_char(c) || c == '-' || c == '.' || (c >= '0' && c <= '9') || c == 0xB7 ||
         (c >= 0x300 && c <= 0x36F) || (c >= 0x203F && c <= 0x2040);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// xsd:language's pattern, [a-zA-Z]{1,8}(-[a-zA-Z0-9]{1,8})*.
bool is_language_tag(std::string_view s) {
  std::size_t start = 0;
  for (bool first = true;; first = false) {
    const std::size_t end = std::min(s.find('-', start), s.size());
    const std::string_view part = s.substr(start, end - start);
    if (part.empty() || part.size() > 8) return false;
    for (char c : part) {
      if (!is_alpha(c) && (first || !is_digit(c))) return false;
    }
    if (end == s.size()) return true;
    start = end + 1;
  }
}

// XSD 1.1 Part 2, 3.3.16: base64Binary, four-character groups of [A-Za-z0-9+/] with single
// spaces allowed between characters, the last group padded "x=" from [AEIMQUYcgkosw048] or "x=="
// from [AQgw].
bool is_base64(std::string_view s) {
  std::string chars;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != ' ') {
      chars.push_back(s[i]);
      continue;
    }
    if (i == 0 || i + 1 == s.size() || s[i + 1] == ' ') return false;
  }
  if (chars.size() % 4 != 0) return false;
  const auto b64 = [](char c) { return is_alpha(c) || is_digit(c) || c == '+' || c == '/'; };
  const std::size_t pad = chars.size() >= 2 && chars.ends_with("==") ? 2
                          : !chars.empty() && chars.back() == '='    ? 1
                                                                     : 0;
  for (std::size_t i = 0; i + pad < chars.size(); ++i) {
    if (!b64(chars[i])) return false;
  }
  if (pad == 0) return true;
  const char last = chars[chars.size() - pad - 1];
  const std::string_view allowed = pad == 2 ? "AQgw" : "AEIMQUYcgkosw048";
  return allowed.find(last) != std::string_view::npos;
}

bool is_hex_binary(std::string_view s) {
  if (s.size() % 2 != 0) return false;
  for (char c : s) {
    if (!is_digit(c) && !((c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'))) return false;
  }
  return true;
}

// RDF 1.1 Concepts, 5.1: rdf:XMLLiteral's lexical space, well-balanced XML content that is
// namespace-well-formed once it stands between a start and an end tag.
bool is_xml_content(std::string_view s) {
  // libxml2 wants its first initialisation on one thread; campaign runs share the process.
  static const bool kInitialised = (xmlInitParser(), true);
  (void)kInitialised;
  const std::string document = std::string("<x>").append(s).append("</x>");
  const std::unique_ptr<xmlParserCtxt, void (*)(xmlParserCtxtPtr)> context(xmlNewParserCtxt(),
                                                                           xmlFreeParserCtxt);
  if (!context) return false;
  xmlDoc* doc =
      xmlCtxtReadMemory(context.get(), document.data(), static_cast<int>(document.size()), nullptr,
                        "UTF-8", XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_NONET);
  const bool ok = doc != nullptr && context->wellFormed != 0 && context->nsWellFormed != 0;
  xmlFreeDoc(doc);
  return ok;
}

enum class Checked {
  kNone,
  kString,
  kNormalizedString,
  kToken,
  kLanguage,
  kName,
  kNcName,
  kNmToken,
  kHexBinary,
  kBase64Binary,
  kDateTime,
  kDateTimeStamp,
  kPlainLiteral,
  kXmlLiteral
};

Checked checked(std::string_view datatype) {
  if (datatype.starts_with(kRdfNs)) {
    const std::string_view name = datatype.substr(kRdfNs.size());
    if (name == "PlainLiteral") return Checked::kPlainLiteral;
    if (name == "XMLLiteral") return Checked::kXmlLiteral;
    return Checked::kNone;
  }
  if (!datatype.starts_with(kXsdNs)) return Checked::kNone;
  static constexpr std::pair<std::string_view, Checked> kNames[] = {
      {"string", Checked::kString},
      {"normalizedString", Checked::kNormalizedString},
      {"token", Checked::kToken},
      {"language", Checked::kLanguage},
      {"Name", Checked::kName},
      {"NCName", Checked::kNcName},
      {"NMTOKEN", Checked::kNmToken},
      {"hexBinary", Checked::kHexBinary},
      {"base64Binary", Checked::kBase64Binary},
      {"dateTime", Checked::kDateTime},
      {"dateTimeStamp", Checked::kDateTimeStamp}};
  const std::string_view name = datatype.substr(kXsdNs.size());
  for (const auto& [n, c] : kNames) {
    if (n == name) return c;
  }
  return Checked::kNone;
}

// The string types: every character an XML character, then each type's own constraint.
bool in_string_space(const std::u32string& text, Checked type) {
  for (char32_t c : text) {
    if (!is_xml_char(c)) return false;
  }
  if (type == Checked::kString) return true;
  for (char32_t c : text) {
    if (c == 0x9 || c == 0xA || c == 0xD) return false;
  }
  if (type == Checked::kNormalizedString) return true;
  if (type == Checked::kToken) {
    if (!text.empty() && (text.front() == ' ' || text.back() == ' ')) return false;
    return text.find(U"  ") == std::u32string::npos;
  }
  if (text.empty()) return false;  // Name, NCName and NMTOKEN have one character at least
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char32_t c = text[i];
    if (type == Checked::kNcName && c == ':') return false;
    if (type == Checked::kNmToken ? !is_name_char(c)
                                  : (i == 0 ? !is_name_start_char(c) : !is_name_char(c))) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool in_lexical_space(std::string_view lexical, std::string_view datatype) {
  const Checked type = checked(datatype);
  if (type == Checked::kNone) return true;
  switch (type) {
    case Checked::kHexBinary:
      return is_hex_binary(lexical);
    case Checked::kBase64Binary:
      return is_base64(lexical);
    case Checked::kDateTime:
    case Checked::kDateTimeStamp:
      return in_moment_lexical_space(lexical, datatype);
    case Checked::kLanguage:
      return is_language_tag(lexical);
    case Checked::kXmlLiteral:
      return base::utf8_code_points(lexical).has_value() && is_xml_content(lexical);
    default:
      break;
  }
  const std::optional<std::u32string> text = base::utf8_code_points(lexical);
  if (!text) return false;
  if (type == Checked::kPlainLiteral) {
    // rdf:PlainLiteral: the text, '@', and a language tag or nothing.
    const std::size_t at = lexical.rfind('@');
    if (at == std::string_view::npos) return false;
    const std::string_view tag = lexical.substr(at + 1);
    return (tag.empty() || is_language_tag(tag)) &&
           in_string_space(*base::utf8_code_points(lexical.substr(0, at)), Checked::kString);
  }
  return in_string_space(*text, type);
}

}  // namespace faultbench::kb::internal
