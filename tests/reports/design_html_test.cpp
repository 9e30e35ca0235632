// design.html: one SVG per expected plot, the tables of design.md, the k_max values.

#include "reports/design/design_html.hpp"

#include <gtest/gtest.h>

#include "reports/design/design_report.hpp"
#include "reports/html/number_format.hpp"

namespace dctsync::reports {
namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class DesignHtmlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const config::Config config{};
    study_ = new sim::DesignStudy(sim::RunDesignStudy(config));
    json_ = new config::Json(DesignJson(*study_, config));
    html_ = new std::string(DesignHtml(*json_));
  }
  static void TearDownTestSuite() {
    delete html_;
    delete json_;
    delete study_;
  }
  static sim::DesignStudy* study_;
  static config::Json* json_;
  static std::string* html_;
};
sim::DesignStudy* DesignHtmlTest::study_ = nullptr;
config::Json* DesignHtmlTest::json_ = nullptr;
std::string* DesignHtmlTest::html_ = nullptr;

TEST_F(DesignHtmlTest, OneSvgPerPlot) {
  // |L|, arg L, |S|, |T|, steps, and a root locus per loop.
  ASSERT_EQ(study_->loops.size(), 2u);
  EXPECT_EQ(Count(*html_, "<svg xmlns"), 5 + 2);
  for (const char* title : {"Open loop |L(jω)|", "Open loop arg L(jω)", "Sensitivity |S(jω)|",
                            "Complementary sensitivity |T(jω)|", "Closed-loop unit-step response",
                            "Root locus of PID (z-plane)", "Root locus of PD (z-plane)"})
    EXPECT_NE(html_->find(std::string("<title>") + title + "</title>"), std::string::npos) << title;
}

TEST_F(DesignHtmlTest, CarriesKmaxAndTheVerdictOfEachLoop) {
  for (const auto& loop : study_->loops) {
    const std::string k_max = html::FormatValue(loop.analysis.gain_limit.k_max);
    EXPECT_GE(Count(*html_, k_max), 2) << loop.name << " k_max " << k_max;  // loops table and root locus
    EXPECT_NE(html_->find("poles at k_max = " + k_max), std::string::npos);
  }
  EXPECT_NE(html_->find("gain headroom to k_max"), std::string::npos);
  EXPECT_NE(html_->find("Ziegler–Nichols step response"), std::string::npos);
  EXPECT_NE(html_->find("S and T of PD against PID"), std::string::npos);
}

TEST_F(DesignHtmlTest, SelfContainedDocument) {
  EXPECT_EQ(html_->rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html_->find("<style>"), std::string::npos);
  EXPECT_EQ(html_->find("<script"), std::string::npos);
  EXPECT_EQ(html_->find("http://"), html_->find("http://www.w3.org/2000/svg"));  // only the SVG namespace
  EXPECT_EQ(html_->find("https://"), std::string::npos);
}

TEST_F(DesignHtmlTest, RootLocusReachesTheUnitCircleAtKmax) {
  const auto& locus = (*json_)["loops"]["PID"]["root_locus"];
  ASSERT_TRUE(locus.is_object());
  EXPECT_EQ(locus["plane"], "z");
  double largest = 0.0;
  const auto& at = locus["poles_at_k_max"];
  for (std::size_t i = 0; i < at["re"].size(); ++i)
    largest = std::max(largest, std::hypot(at["re"][i].get<double>(), at["im"][i].get<double>()));
  EXPECT_NEAR(largest, 1.0, 1e-6);
}

TEST_F(DesignHtmlTest, MalformedDesignJsonThrows) {
  config::Json broken = *json_;
  broken["loops"]["PID"].erase("margins");
  EXPECT_THROW(DesignHtml(broken), config::Json::exception);
}

}  // namespace
}  // namespace dctsync::reports
