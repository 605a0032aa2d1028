// The report library (src/report/report.cc): statistics across seeds and the page writers that
// `sinav reproduce` and `sinav sweep --report` share.
#include "sinav/report/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace sinav {
namespace {

TEST(SeedStats, MeanSampleStdAndStudentTHalfWidth) {
  const SeedStats s = seed_stats({1.0, 2.0, 3.0});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.std, 1.0);
  EXPECT_NEAR(s.ci95, 4.303 / std::sqrt(3.0), 1e-3);  // t(0.975, 2 dof) = 4.303
  const SeedStats one = seed_stats({5.0});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.ci95, 0.0);  // no spread from one seed
  EXPECT_EQ(seed_stats({}).n, 0);
}

ReportPage sample_page() {
  ReportPage p;
  p.title = "sweep <x>";
  p.intro = "about";
  p.facts = {"Plan: a|b"};
  p.tables.push_back({"Results", {"config", "success"}, {{"si|1", "0.9 ± 0.1"}}, "note"});
  return p;
}

TEST(ReportPage, MarkdownTablesEscapeTheirCells) {
  const std::string md = page_markdown(sample_page());
  EXPECT_EQ(md.rfind("# sweep <x>\n\nabout\n\n- Plan: a|b\n\n## Results\n\n", 0), 0u) << md;
  EXPECT_NE(md.find("| config | success |\n|---|---|\n| si\\|1 | 0.9 ± 0.1 |\n\nnote\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("## Figures"), std::string::npos);  // no figures, no section
}

TEST(ReportPage, HtmlEscapesTextAndStandsAlone) {
  const std::string html = page_html(sample_page(), ".");
  EXPECT_NE(html.find("<h1>sweep &lt;x&gt;</h1>"), std::string::npos);
  EXPECT_NE(html.find("<td>si|1</td>"), std::string::npos);
  EXPECT_EQ(html.find("<x>"), std::string::npos);
  EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(html.find("</body></html>"), std::string::npos);
}

}  // namespace
}  // namespace sinav
