#pragma once
// The files a report links to, read back from its text: the tests check that each exists.

#include <string>
#include <vector>

namespace faultbench::renders {

// Every target that follows `opening` up to `closing`: "](" and ')' for Markdown links and
// images, `src="` or `href="` and '"' for HTML.
inline std::vector<std::string> links_in(const std::string& text, const std::string& opening,
                                         char closing) {
  std::vector<std::string> out;
  for (std::size_t at = text.find(opening); at != std::string::npos;
       at = text.find(opening, at + 1)) {
    const std::size_t begin = at + opening.size(), end = text.find(closing, begin);
    if (end != std::string::npos) out.push_back(text.substr(begin, end - begin));
  }
  return out;
}

// The links of a report.md and its report.html, Markdown first.
inline std::vector<std::string> report_links(const std::string& markdown, const std::string& html) {
  std::vector<std::string> out = links_in(markdown, "](", ')');
  for (const char* opening : {"src=\"", "href=\""}) {
    for (const std::string& l : links_in(html, opening, '"')) out.push_back(l);
  }
  return out;
}

}  // namespace faultbench::renders
