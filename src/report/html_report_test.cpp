#include "report/html_report.hpp"

#include <gtest/gtest.h>

namespace swarmmap::report {
namespace {

TEST(HtmlReport, EscapesAndListsRobotsImagesAndText) {
  HtmlReport r;
  r.title = "run <1>";
  r.summary = {{"sim_time_s", "300"}};
  r.metrics = nlohmann::json::parse(R"({"robots":[{"name":"r0","distance_m":12.5,
      "sections_entered":[{"section":"1","first_entry_s":0.0},{"section":"2","first_entry_s":41.2}]}]})");
  r.images = {{"plots/a.png", "trajectory"}};
  r.text_sections = {{"Scenario", "a: <b>"}};
  const std::string h = render_html(r);
  EXPECT_NE(h.find("<title>run &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(h.find("<th>r0</th>"), std::string::npos);
  EXPECT_NE(h.find("<td>12.5</td>"), std::string::npos);
  EXPECT_NE(h.find("1 (0 s), 2 (41 s)"), std::string::npos);
  EXPECT_NE(h.find("src=\"plots/a.png\""), std::string::npos);
  EXPECT_NE(h.find("a: &lt;b&gt;"), std::string::npos);
  EXPECT_EQ(h.find("<b>"), std::string::npos);
}

}  // namespace
}  // namespace swarmmap::report
