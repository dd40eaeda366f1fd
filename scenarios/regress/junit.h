#pragma once
// JUnit XML of a regression run, as CI systems (Jenkins, GitLab, GitHub) read it: one
// <testcase classname="<scenario>" name="<tracker>"> per scenario x tracker, a <failure> with
// the FAIL lines as its message, an <error> for a run that did not finish.
#include <string>

#include "scenarios/regress/regress.h"

namespace ldt::scenarios {

/// The whole XML document.
std::string JUnitXml(const RegressResult& result);

}  // namespace ldt::scenarios
