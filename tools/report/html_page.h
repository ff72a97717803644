#pragma once

#include <string>

namespace wmr {

/// A whole self-contained HTML5 document: `nav` (HTML, e.g. a link back to the index;
/// may be empty) on top, `title` (plain text, escaped here) as its <title> and <h1>,
/// `body` (HTML) below it, the stylesheet inline and nothing fetched
/// from the network. It reads on a phone: a viewport meta tag, tables inside
/// <div class="scroll"> scroll sideways instead of widening the page, images and SVG
/// scale to the width. Classes the stylesheet knows: ok/worse/better/same/neutral/missing
/// on text (verdicts and statuses), num on right-aligned cells, thumb on thumbnails,
/// plots on a grid of figures.
std::string html_page(const std::string& title, const std::string& body,
                      const std::string& nav = {});

}  // namespace wmr
