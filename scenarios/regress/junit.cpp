#include "scenarios/regress/junit.h"

#include "common/text.h"

namespace ldt::scenarios {

std::string JUnitXml(const RegressResult& r) {
  int failures = 0, errors = 0;
  double total = 0;
  for (const RegressCase& c : r.cases) {
    if (!c.error.empty())
      ++errors;
    else if (!c.Passed())
      ++failures;
    total += c.seconds;
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"ldtrack regress\" tests=\"" + std::to_string(r.cases.size()) +
       "\" failures=\"" + std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
       "\">\n";
  x += "  <testsuite name=\"ldtrack regress tier " + XmlEscape(r.tier) + "\" tests=\"" +
       std::to_string(r.cases.size()) + "\" failures=\"" + std::to_string(failures) +
       "\" errors=\"" + std::to_string(errors) + "\" time=\"" + FormatFixed(total, 3) + "\">\n";
  for (const RegressCase& c : r.cases) {
    x += "    <testcase classname=\"" + XmlEscape(c.scenario) + "\" name=\"" +
         XmlEscape(c.tracker) + "\" time=\"" + FormatFixed(c.seconds, 3) + "\"";
    if (c.Passed()) {
      x += "/>\n";
      continue;
    }
    const std::string tag = c.error.empty() ? "failure" : "error";
    const std::string message = CaseFailureMessage(c);
    x += ">\n      <" + tag + " message=\"" + XmlEscape(message) + "\">" + XmlEscape(message) +
         "</" + tag + ">\n    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

}  // namespace ldt::scenarios
