#include "tools/report/html_page.h"

#include "tools/report/html_text.h"

namespace wmr {
namespace {

constexpr const char* kStyle = R"css(
:root { color-scheme: light; --fg: #1d232a; --muted: #5b6570; --rule: #d5dbe1; --head: #eef2f5; }
* { box-sizing: border-box; }
body { margin: 0 auto; max-width: 1200px; padding: 12px 16px 32px; color: var(--fg);
  font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; }
h1 { font-size: 1.5em; margin: 0.3em 0 0.4em; overflow-wrap: anywhere; }
h2 { font-size: 1.2em; margin: 1.4em 0 0.5em; }
p, li { overflow-wrap: anywhere; }
a { color: #0b5cad; }
nav { font-size: 0.9em; margin-bottom: 4px; }
.scroll { overflow-x: auto; -webkit-overflow-scrolling: touch; margin: 0 0 1em; border: 1px solid var(--rule); }
table { border-collapse: collapse; width: 100%; font-size: 0.92em; }
th, td { padding: 5px 8px; border-bottom: 1px solid var(--rule); text-align: left; vertical-align: middle; white-space: nowrap; }
th { background: var(--head); font-weight: 600; white-space: normal; min-width: 5em; }
td.name { white-space: normal; min-width: 9em; max-width: 18em; }
td.name small, td.name a { overflow-wrap: anywhere; }
td.wrap { white-space: normal; min-width: 10em; }
.num { text-align: right; font-variant-numeric: tabular-nums; }
code { font-size: 0.92em; overflow-wrap: anywhere; }
.ok, .better { color: #14703a; }
.worse, .fail { color: #b3261e; font-weight: 600; }
.same, .neutral, .muted { color: var(--muted); }
.missing, .new { color: #8a5a00; }
.badge { display: inline-block; padding: 1px 7px; border-radius: 9px; font-size: 0.85em; font-weight: 600; color: #fff; background: #6b7680; }
.badge.ok { background: #1e7f45; color: #fff; }
.badge.fail { background: #b3261e; color: #fff; }
.badge.diverged, .badge.error { background: #7a1fa2; color: #fff; }
.badge.regression { background: #c25400; color: #fff; }
img.thumb, svg.thumb { width: 120px; height: 80px; object-fit: contain; background: #fff; border: 1px solid var(--rule); display: block; }
.plots { display: grid; grid-template-columns: repeat(auto-fill, minmax(320px, 1fr)); gap: 12px; }
figure { margin: 0; }
figure img, figure svg, video { width: 100%; height: auto; border: 1px solid var(--rule); background: #fff; }
figure.wide { max-width: 760px; }
video { max-width: 760px; }
figcaption { font-size: 0.9em; color: var(--muted); }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 2px 14px; margin: 0 0 1em; }
dl.facts dt { color: var(--muted); }
dl.facts dd { margin: 0; overflow-wrap: anywhere; }
@media (max-width: 600px) { body { padding: 8px 10px 24px; font-size: 14px; }
  .more { display: none; } td.name, th { min-width: 0; }
  img.thumb, svg.thumb { width: 72px; height: 48px; } th, td { padding: 4px 5px; }
  .plots { grid-template-columns: 1fr; } dl.facts { grid-template-columns: 1fr; } dl.facts dd { margin-bottom: 4px; } }
)css";

}  // namespace

std::string html_page(const std::string& title, const std::string& body, const std::string& nav) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>" +
      html_escape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  if (!nav.empty()) html += "<nav>" + nav + "</nav>\n";
  html += "<h1>" + html_escape(title) + "</h1>\n" + body + "</body>\n</html>\n";
  return html;
}

}  // namespace wmr
