#include "renders/report_document.h"

#include <filesystem>
#include <fstream>

#include "base/check.h"
#include "base/error.h"
#include "base/strings.h"

namespace faultbench::renders {

namespace {

namespace fs = std::filesystem;

// A table cell on one line, its pipes escaped.
std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else {
      out += (c == '\n' ? ' ' : c);
    }
  }
  return out.empty() ? " " : out;
}

// A path in a link: spaces and parentheses would end a Markdown link early.
std::string link_path(const std::string& path) {
  std::string out;
  for (char c : path) {
    if (c == ' ') {
      out += "%20";
    } else if (c == '(') {
      out += "%28";
    } else if (c == ')') {
      out += "%29";
    } else {
      out += c;
    }
  }
  return out;
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw base::InputError(temporary + ": write failed");
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw base::InputError(path + ": cannot rename into place: " + ec.message());
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1320px;margin:2em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:1em 0}"
    "th,td{border:1px solid #bbb;padding:.3em .6em;text-align:left}"
    "th{background:#eee}figure{margin:1em 0}img{max-width:100%;border:1px solid #ccc}"
    "figcaption{color:#555;font-size:.9em}details{margin:.3em 0}summary{cursor:pointer}";

}  // namespace

ReportDocument::ReportDocument(std::string title) : title_(std::move(title)) {}

void ReportDocument::heading(const std::string& text) {
  blocks_.push_back({Block::Kind::kHeading, {text}, {}});
}

void ReportDocument::paragraph(const std::string& text) {
  blocks_.push_back({Block::Kind::kParagraph, {text}, {}});
}

void ReportDocument::bullets(const std::vector<std::string>& items) {
  blocks_.push_back({Block::Kind::kBullets, items, {}});
}

void ReportDocument::details(const std::string& summary, const std::vector<std::string>& items) {
  Block b{Block::Kind::kDetails, {summary}, {}};
  b.text.insert(b.text.end(), items.begin(), items.end());
  blocks_.push_back(std::move(b));
}

void ReportDocument::table(const ReportTable& table) {
  for (const auto& row : table.rows) FB_CHECK(row.size() == table.header.size());
  blocks_.push_back({Block::Kind::kTable, {}, table});
}

void ReportDocument::image(const std::string& path, const std::string& caption,
                           const std::string& link) {
  blocks_.push_back({Block::Kind::kImage, {path, caption, link}, {}});
}

void ReportDocument::links(const std::vector<std::pair<std::string, std::string>>& items) {
  Block b{Block::Kind::kLinks, {}, {}};
  for (const auto& [path, text] : items) b.text.insert(b.text.end(), {path, text});
  blocks_.push_back(std::move(b));
}

std::string ReportDocument::markdown() const {
  std::string out = "# " + title_ + "\n";
  for (const Block& b : blocks_) {
    out += '\n';
    switch (b.kind) {
      case Block::Kind::kHeading:
        out += "## " + b.text[0] + "\n";
        break;
      case Block::Kind::kParagraph:
        out += b.text[0] + "\n";
        break;
      case Block::Kind::kBullets:
        for (const std::string& item : b.text) out += "- " + item + "\n";
        break;
      case Block::Kind::kDetails:
        out += "<details><summary>" + base::markup_escape(b.text[0]) + "</summary>\n\n";
        for (std::size_t i = 1; i < b.text.size(); ++i) out += "- " + b.text[i] + "\n";
        out += "\n</details>\n";
        break;
      case Block::Kind::kTable: {
        auto row = [&](const std::vector<std::string>& cells) {
          for (const std::string& c : cells) out += "| " + markdown_cell(c) + " ";
          out += "|\n";
        };
        row(b.table.header);
        for (std::size_t i = 0; i < b.table.header.size(); ++i) out += "|---";
        out += "|\n";
        for (const auto& r : b.table.rows) row(r);
        break;
      }
      case Block::Kind::kImage: {
        const std::string img = "![" + b.text[1] + "](" + link_path(b.text[0]) + ")";
        out += b.text[2].empty() ? img : "[" + img + "](" + link_path(b.text[2]) + ")";
        out += "\n\n*" + b.text[1] + "*\n";
        break;
      }
      case Block::Kind::kLinks:
        for (std::size_t i = 0; i + 1 < b.text.size(); i += 2) {
          out += "- [" + b.text[i + 1] + "](" + link_path(b.text[i]) + ")\n";
        }
        break;
    }
  }
  return out;
}

std::string ReportDocument::html() const {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      base::markup_escape(title_) + "</title>\n<style>" + kStyle +
      "</style>\n</head>\n<body>\n<h1>" + base::markup_escape(title_) + "</h1>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::kHeading:
        out += "<h2>" + base::markup_escape(b.text[0]) + "</h2>\n";
        break;
      case Block::Kind::kParagraph:
        out += "<p>" + base::markup_escape(b.text[0]) + "</p>\n";
        break;
      case Block::Kind::kBullets:
        out += "<ul>\n";
        for (const std::string& item : b.text)
          out += "<li>" + base::markup_escape(item) + "</li>\n";
        out += "</ul>\n";
        break;
      case Block::Kind::kDetails:
        out += "<details><summary>" + base::markup_escape(b.text[0]) + "</summary>\n<ul>\n";
        for (std::size_t i = 1; i < b.text.size(); ++i)
          out += "<li>" + base::markup_escape(b.text[i]) + "</li>\n";
        out += "</ul>\n</details>\n";
        break;
      case Block::Kind::kTable:
        out += "<table>\n<tr>";
        for (const std::string& h : b.table.header)
          out += "<th>" + base::markup_escape(h) + "</th>";
        out += "</tr>\n";
        for (const auto& r : b.table.rows) {
          out += "<tr>";
          for (const std::string& c : r) out += "<td>" + base::markup_escape(c) + "</td>";
          out += "</tr>\n";
        }
        out += "</table>\n";
        break;
      case Block::Kind::kImage: {
        const std::string img = "<img src=\"" + base::markup_escape(link_path(b.text[0])) +
                                "\" alt=\"" + base::markup_escape(b.text[1]) + "\">";
        out += "<figure>" +
               (b.text[2].empty() ? img
                                  : "<a href=\"" + base::markup_escape(link_path(b.text[2])) +
                                        "\">" + img + "</a>") +
               "<figcaption>" + base::markup_escape(b.text[1]) + "</figcaption></figure>\n";
        break;
      }
      case Block::Kind::kLinks:
        out += "<ul>\n";
        for (std::size_t i = 0; i + 1 < b.text.size(); i += 2) {
          out += "<li><a href=\"" + base::markup_escape(link_path(b.text[i])) + "\">" +
                 base::markup_escape(b.text[i + 1]) + "</a></li>\n";
        }
        out += "</ul>\n";
        break;
    }
  }
  return out + "</body>\n</html>\n";
}

std::vector<std::string> ReportDocument::linked_paths() const {
  std::vector<std::string> out;
  for (const Block& b : blocks_) {
    if (b.kind == Block::Kind::kImage) {
      out.push_back(b.text[0]);
      if (!b.text[2].empty()) out.push_back(b.text[2]);
    } else if (b.kind == Block::Kind::kLinks) {
      for (std::size_t i = 0; i < b.text.size(); i += 2) out.push_back(b.text[i]);
    }
  }
  return out;
}

std::vector<std::string> write_report(const ReportDocument& report, const std::string& dir) {
  for (const std::string& p : report.linked_paths()) {
    if (!fs::exists(fs::path(dir) / p)) {
      throw base::InputError((fs::path(dir) / "report.md").string() + ": links to " + p +
                             ", which does not exist");
    }
  }
  const std::string md = (fs::path(dir) / "report.md").string();
  const std::string html = (fs::path(dir) / "report.html").string();
  write_atomically(md, report.markdown());
  write_atomically(html, report.html());
  return {md, html};
}

}  // namespace faultbench::renders
