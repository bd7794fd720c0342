// SPDX-License-Identifier: GPL-3.0-or-later
#include "choreoseg/report_html.h"

#include "choreoseg/report_assets.h"
#include "choreoseg/report_page_json.h"

namespace choreoseg::report {

namespace {
// JSON inside <script>: a "<" could close the element ("</script>") or open a comment, and
// "<" appears only inside JSON strings, where \u003c means the same character.
std::string script_safe_json(const std::string& json) {
    std::string out;
    out.reserve(json.size());
    for (char c : json) {
        if (c == '<')
            out += "\\u003c";
        else
            out += c;
    }
    return out;
}
}  // namespace

std::string html_escape(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string render_report_html(const ReportData& data) {
    const std::string title = html_escape(data.title.empty() ? "choreoseg report" : data.title);
    std::string html;
    html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    // No network: forbid every fetch except inline code and the audio beside the page.
    html += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
            "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:; "
            "media-src 'self' data: blob: file:\">\n";
    html += "<meta name=\"generator\" content=\"choreoseg report\">\n";
    html += "<title>" + title + "</title>\n<style>\n" + report_page_css() + "</style>\n</head>\n<body>\n";
    html += "<noscript>This report draws with JavaScript; please enable it.</noscript>\n";
    html += "<div id=\"app\"></div>\n";
    html += "<script type=\"application/json\" id=\"report-data\">" + script_safe_json(page_json(data).dump()) +
            "</script>\n";
    html += "<script>\n" + report_page_js() + "</script>\n</body>\n</html>\n";
    return html;
}

}  // namespace choreoseg::report
