// design.html: one SVG per expected plot, the tables of design.md, the k_max values.

#include "reports/design/design_html.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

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
  // |L|, arg L, |S|, |T|, steps, a root locus and a stabilizing region per loop, and |S|, |T| of
  // the first loop with each transport feedback.
  ASSERT_EQ(study_->loops.size(), 2u);
  EXPECT_EQ(Count(*html_, "<svg xmlns"), 5 + 2 + 2 + 2);
  for (const char* title : {"Open loop |L(jω)|", "Open loop arg L(jω)", "Sensitivity |S(jω)|",
                            "Complementary sensitivity |T(jω)|", "Closed-loop unit-step response",
                            "Root locus of PID (z-plane)", "Root locus of PD (z-plane)",
                            "Sensitivity |S(jω)| of PID by feedback", "Complementary sensitivity |T(jω)| of PID by feedback"})
    EXPECT_NE(html_->find(std::string("<title>") + title + "</title>"), std::string::npos) << title;
  for (const char* loop : {"PID", "PD"})
    EXPECT_NE(html_->find(std::string("<title>Stabilizing (K, K_i) of ") + loop + " at K_d = "), std::string::npos);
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

TEST_F(DesignHtmlTest, RegionPlotMarksTheLoopKmaxZieglerNicholsAndTunedPoint) {
  const config::Json tune = {{"tuned", {{"parameters", {{"controller.transport.before_sync.K_N_per_m", 9000.0},
                                                        {"controller.transport.before_sync.Ki_per_s", 20.0}}}}}};
  const auto tuned = TunedPointOf(tune);
  ASSERT_TRUE(tuned);
  EXPECT_EQ(tuned->K, 9000.0);
  EXPECT_FALSE(tuned->Kd_s);
  const std::string page = DesignHtml(*json_, tuned);
  for (const char* legend : {"stability boundary (D-decomposition)", "meets |GM| ≥ 6 dB, PM ≥ 45°",
                             "Ziegler–Nichols seed", "tuned (tune.json)", "(K_i fixed)"})
    EXPECT_NE(page.find(legend), std::string::npos) << legend;
  EXPECT_EQ(html_->find("tuned (tune.json)"), std::string::npos);  // only when a tune.json is given
  EXPECT_FALSE(TunedPointOf(config::Json{{"tuned", {{"parameters", config::Json::object()}}}}));
  EXPECT_NE(html_->find("Disk margins and stabilizing regions"), std::string::npos);
}

// Renders design.html in headless Chromium (Debian `chromium`, installed by scripts/setup.sh):
// the page loads without console errors and its DOM holds the region plots and disk margins.
TEST_F(DesignHtmlTest, RendersInHeadlessChromiumWithoutConsoleErrors) {
  const char* chromium = "/usr/bin/chromium";
  if (!std::filesystem::exists(chromium)) GTEST_SKIP() << "no " << chromium << " (scripts/setup.sh installs it)";
  const auto folder = std::filesystem::temp_directory_path() / ("dctsync_design_html_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const auto page = folder / "design.html";
  std::ofstream(page) << *html_;
  const std::string command = std::string(chromium) +
                              " --headless --no-sandbox --disable-gpu --enable-logging=stderr --v=0"
                              " --user-data-dir=" + (folder / "profile").string() +
                              " --screenshot=" + (folder / "design.png").string() + " --window-size=1000,3000"
                              " --dump-dom file://" + page.string() + " > " + (folder / "dom.html").string() + " 2> " +
                              (folder / "log.txt").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream dom_in(folder / "dom.html"), log_in(folder / "log.txt");
  const std::string dom((std::istreambuf_iterator<char>(dom_in)), {}), log((std::istreambuf_iterator<char>(log_in)), {});
  EXPECT_EQ(log.find(":CONSOLE"), std::string::npos) << log;  // e.g. "INFO:CONSOLE:1] \"Uncaught Error ...\""
  EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
  EXPECT_NE(dom.find("Stabilizing regions (D-decomposition)"), std::string::npos);
  EXPECT_NE(dom.find("Stabilizing (K, K_i) of PID"), std::string::npos);
  EXPECT_NE(dom.find("Disk margins and stabilizing regions"), std::string::npos);
  EXPECT_EQ(Count(dom, "<svg"), Count(*html_, "<svg"));
  EXPECT_TRUE(std::filesystem::exists(folder / "design.png"));
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace dctsync::reports
