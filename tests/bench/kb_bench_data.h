#pragma once
// The telemetry-shaped Turtle the knowledge-tier benchmarks read and query: observations of a
// type and nine xsd:double readings each (10 triples an observation).

#include <string>

namespace faultbench::kb::bench {

inline std::string telemetry_turtle(int observations) {
  std::string text =
      "@prefix ex: <http://example.org/jackal#> .\n"
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n";
  for (int i = 0; i < observations; ++i) {
    text.append("ex:obs").append(std::to_string(i)).append(" a ex:Observation");
    for (int k = 0; k < 9; ++k) {
      text.append(" ;\n  ex:p").append(std::to_string(k)).append(" \"");
      text.append(std::to_string(i * 0.001 + k)).append("\"^^xsd:double");
    }
    text.append(" .\n");
  }
  return text;
}

}  // namespace faultbench::kb::bench
