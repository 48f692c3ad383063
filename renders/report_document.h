#pragma once
// A report as a list of blocks (headings, paragraphs, lists, tables, images) written both as
// Markdown and as self-contained HTML, the images linked beside it. Run and campaign reports
// are built on it.

#include <string>
#include <utility>
#include <vector>

namespace faultbench::renders {

struct ReportTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header
};

class ReportDocument {
 public:
  explicit ReportDocument(std::string title);

  void heading(const std::string& text);  // a section
  void paragraph(const std::string& text);
  void bullets(const std::vector<std::string>& items);
  // A folded list: only `summary` shows until the reader opens it (HTML's <details>, which
  // GitHub's Markdown renders too).
  void details(const std::string& summary, const std::vector<std::string>& items);
  void table(const ReportTable& table);
  // An image by its path relative to the report's directory, with a caption; `link`, if given,
  // is what a click opens (an SVG of the same plot).
  void image(const std::string& path, const std::string& caption, const std::string& link = {});
  // A list of links to files relative to the report's directory: (path, text) each.
  void links(const std::vector<std::pair<std::string, std::string>>& items);

  std::string markdown() const;
  std::string html() const;
  // Every path the report links to, in order.
  std::vector<std::string> linked_paths() const;

 private:
  struct Block {
    enum class Kind { kHeading, kParagraph, kBullets, kDetails, kTable, kImage, kLinks };
    Kind kind;
    // heading/paragraph: one; bullets: each; details: the summary, then each item; image: path,
    // caption, link
    std::vector<std::string> text;
    ReportTable table;
  };
  std::string title_;
  std::vector<Block> blocks_;
};

// Writes report.md and report.html into `dir`, each through a temporary file renamed into
// place, so neither is ever half-written. Returns their paths. Throws base::InputError naming
// the file when it cannot write, or when the report links to a file that `dir` lacks.
std::vector<std::string> write_report(const ReportDocument& report, const std::string& dir);

}  // namespace faultbench::renders
