// Opens the HTML reports of `wmrsim check --baseline` and `wmrsim sweep` in headless
// Chromium (Debian's `chromium`, which tools/setup installs): each page loads with no
// console message (the pages carry no script, so any message is an error), every
// relative src/href resolves to a file next to it and none points at the network, and
// the screenshot at laptop and phone widths is not blank; the check's index keeps its
// key columns and fits at phone width.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "tests/tools/cli_test_support.h"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

namespace wmr {
namespace {

namespace fs = std::filesystem;
using wmr::testing::CliTest;
using wmr::testing::kSource;
using wmr::testing::slurp;

bool have_chromium() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

std::string percent_decoded(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size()) {
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string html_unescaped(std::string text) {
  for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}}) {
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at)) {
      text.replace(at, entity.size(), c);
      at += c.size();
    }
  }
  return text;
}

// Every src and href of `page`: relative ones must name an existing file, none the network.
void expect_links_resolve(const fs::path& page) {
  const std::string html = slurp(page);
  const std::regex link("(src|href)=\"([^\"]*)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it) {
    const std::string target = html_unescaped((*it)[2].str());
    EXPECT_EQ(target.find("://"), std::string::npos) << page << " fetches " << target;
    if (target.find("://") != std::string::npos || target.rfind('#', 0) == 0) continue;
    EXPECT_TRUE(fs::exists(page.parent_path() / percent_decoded(target)))
        << page << " links a missing " << target;
    ++links;
  }
  EXPECT_GT(links, 0) << page;
}

class ReportBrowser : public CliTest {
 protected:
  // Screenshots `page` at width x height; expects no console message and a picture with
  // content: its grey levels spread (standard deviation over 8 of 255) and more than 2 %
  // of its pixels not the white background.
  void expect_renders(const fs::path& page, int width, int height, const std::string& shot_name) {
    const fs::path shot = dir_ / (shot_name + ".png");
    const fs::path log = dir_ / (shot_name + ".log");
    const std::string command =
        "cd " + dir_.string() + " && timeout 120 chromium --headless --disable-gpu --no-sandbox " +
        "--no-first-run --user-data-dir=" + (dir_ / "chromium-profile").string() +
        " --enable-logging=stderr --v=0 --window-size=" + std::to_string(width) + "," +
        std::to_string(height) + " --screenshot=" + shot.string() + " 'file://" +
        fs::absolute(page).string() + "' > /dev/null 2> " + log.string();
    ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << slurp(log);
    const std::string messages = slurp(log);
    EXPECT_EQ(messages.find(":CONSOLE"), std::string::npos) << page << ":\n" << messages;

    int w = 0, h = 0, channels = 0;
    unsigned char* pixels = stbi_load(shot.c_str(), &w, &h, &channels, 3);
    ASSERT_NE(pixels, nullptr) << shot;
    EXPECT_EQ(w, width);
    EXPECT_EQ(h, height);
    double sum = 0.0, sum_sq = 0.0;
    long inked = 0;
    const long n = static_cast<long>(w) * h;
    for (long i = 0; i < n; ++i) {
      const double grey = (pixels[3 * i] + pixels[3 * i + 1] + pixels[3 * i + 2]) / 3.0;
      sum += grey;
      sum_sq += grey * grey;
      inked += grey < 245.0 ? 1 : 0;
    }
    stbi_image_free(pixels);
    const double mean = sum / static_cast<double>(n);
    const double stddev = std::sqrt(std::max(0.0, sum_sq / static_cast<double>(n) - mean * mean));
    EXPECT_GT(stddev, 8.0) << shot << " looks blank";
    EXPECT_GT(static_cast<double>(inked) / static_cast<double>(n), 0.02) << shot << " looks blank";
  }

  // The layout Chromium gives `page` at width x height, measured by a copy of it with a
  // script at its end (the page itself carries none): "PROBE {...}" with how far the
  // scores table and the page overflow their boxes [px] and the column headings shown.
  std::string layout_probe(const fs::path& page, int width, int height) {
    const fs::path probe = page.parent_path() / ("probe_" + std::to_string(width) + ".html");
    std::string html = slurp(page);
    html.insert(html.rfind("</body>"),
                "<pre id=\"probe\"></pre><script>\n"
                "const box = document.querySelector('.scroll');\n"
                "const shown = [...document.querySelectorAll('thead th')]\n"
                "  .filter(th => th.getClientRects().length > 0).map(th => th.textContent);\n"
                "const root = document.documentElement;\n"
                "document.getElementById('probe').textContent = 'PROBE ' + JSON.stringify({\n"
                "  table_overflow: box.scrollWidth - box.clientWidth,\n"
                "  page_overflow: root.scrollWidth - root.clientWidth, shown});\n"
                "</script>");
    std::ofstream(probe) << html;
    const fs::path dom = dir_ / ("probe_" + std::to_string(width) + ".dom");
    const std::string command =
        "cd " + dir_.string() + " && timeout 120 chromium --headless --disable-gpu --no-sandbox " +
        "--no-first-run --user-data-dir=" + (dir_ / "chromium-profile").string() +
        " --window-size=" + std::to_string(width) + "," + std::to_string(height) +
        " --dump-dom 'file://" + fs::absolute(probe).string() + "' > " + dom.string() +
        " 2> /dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    fs::remove(probe);
    const std::string text = slurp(dom);
    const std::size_t at = text.find("PROBE {");
    if (at == std::string::npos) return "";
    return text.substr(at + 6, text.find("</pre>", at) - at - 6);
  }
};

TEST_F(ReportBrowser, CheckIndexReadsAtPhoneWidth) {
  if (!have_chromium()) GTEST_SKIP() << "chromium is not installed (tools/setup installs it)";
  // A long file name and a baseline: the widest rows the index writes.
  circle_scenario("suite/alpha.yaml", 2.0, "{rms_position_error_m: {max: 1.0}}");
  circle_scenario("suite/a_scenario_with_a_long_descriptive_name.yaml", 2.0,
                  "{rms_position_error_m: {max: 0.001}}");
  ASSERT_EQ(wmrsim("check suite --out base").exit_code, 1);
  ASSERT_EQ(wmrsim("check suite --out now --baseline base --fail-on-regression 5").exit_code, 1);
  // Phone (390 px, an iPhone 12-15's CSS width): status, scenario and the main metric,
  // with nothing to scroll sideways; the rest is on the scenario's page.
  const std::string phone = layout_probe(dir_ / "now/index.html", 390, 844);
  EXPECT_NE(phone.find("\"table_overflow\":0,"), std::string::npos) << phone;
  EXPECT_NE(phone.find("\"page_overflow\":0,"), std::string::npos) << phone;
  EXPECT_NE(phone.find("\"shown\":[\"status\",\"scenario\",\"RMS position error [m]\"]"),
            std::string::npos)
      << phone;
  // Laptop (1280 px): every column.
  const std::string laptop = layout_probe(dir_ / "now/index.html", 1280, 800);
  EXPECT_NE(laptop.find("\"shown\":[\"\",\"status\",\"scenario\",\"RMS position error "
                        "[m]\",\"max position error [m]\",\"final position error [m]\",\"RMS "
                        "heading error [rad]\",\"settling time [s]\",\"worse\",\"better\","
                        "\"details\"]"),
            std::string::npos)
      << laptop;
}

TEST_F(ReportBrowser, CheckIndexAndScenarioPagesLoadAndAreNotBlank) {
  if (!have_chromium()) GTEST_SKIP() << "chromium is not installed (tools/setup installs it)";
  circle_scenario("suite/alpha.yaml", 3.0, "{rms_position_error_m: {max: 1.0}}");
  circle_scenario("suite/odd<&\"'.yaml", 3.0, "{rms_position_error_m: {max: 0.001}}");
  ASSERT_EQ(wmrsim("check suite --out base").exit_code, 1);
  const auto r = wmrsim("check suite --out now --baseline base --plots");
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  for (const fs::path& page : {dir_ / "now/index.html", dir_ / "now/alpha/report.html",
                               dir_ / "now/odd<&\"'/report.html"}) {
    expect_links_resolve(page);
  }
  expect_renders(dir_ / "now/index.html", 1280, 800, "index_laptop");
  expect_renders(dir_ / "now/index.html", 390, 844, "index_phone");
  expect_renders(dir_ / "now/alpha/report.html", 1280, 1600, "scenario_laptop");
  expect_renders(dir_ / "now/alpha/report.html", 390, 1600, "scenario_phone");
}

TEST_F(ReportBrowser, SweepPageWithItsHeatMapLoads) {
  if (!have_chromium()) GTEST_SKIP() << "chromium is not installed (tools/setup installs it)";
  std::ofstream(dir_ / "grid.yaml")
      << "name: grid\nbase: " << (kSource / "scenarios/paper_circle_kinematic.yaml").string()
      << "\nset: {duration: 2.0}\ngrid:\n  controller.gains.k: [0.5, 2.0]\n"
      << "  controller.gains.c: [0.5, 1.0, 2.0]\n";
  const auto r = wmrsim("sweep grid.yaml --out sweep --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string html = slurp(dir_ / "sweep/index.html");
  EXPECT_NE(html.find("controller.gains.k"), std::string::npos);
  EXPECT_NE(html.find("mean per cell"), std::string::npos);  // the heat map is there
  expect_links_resolve(dir_ / "sweep/index.html");
  expect_renders(dir_ / "sweep/index.html", 1280, 900, "sweep_laptop");
}

}  // namespace
}  // namespace wmr
