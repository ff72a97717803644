#pragma once

#include <string>
#include <string_view>

namespace wmr {

/// `text` safe inside HTML element content and double- or single-quoted attribute
/// values: & < > " ' become entities. Scenario names and file paths go through here.
std::string html_escape(std::string_view text);

/// A relative path as an href/src value: every byte other than unreserved URL
/// characters and '/' percent-encoded (a folder named "a#b" or "<x>" still links),
/// then HTML-escaped.
std::string html_href(std::string_view relative_path);

}  // namespace wmr
