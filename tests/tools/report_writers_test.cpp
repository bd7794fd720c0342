// SPDX-License-Identifier: GPL-3.0-or-later
// The HTML page and the SVG plot written from a hand-built ReportData.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "choreoseg/report_data.h"
#include "choreoseg/report_encoding.h"
#include "choreoseg/report_html.h"
#include "choreoseg/report_svg.h"

namespace choreoseg::report {
namespace {

std::size_t count(const std::string& text, const std::string& needle) {
    std::size_t n = 0;
    for (auto p = text.find(needle); p != std::string::npos; p = text.find(needle, p + needle.size())) ++n;
    return n;
}

ReportData small_report() {
    ReportData d;
    d.title = "small";
    d.method = "okada";
    d.audio_src = "song.wav";
    d.duration_s = 8.0;
    d.bpm = 120.0;
    for (int i = 0; i < 16; ++i) d.beats.push_back(0.25 + 0.5 * i);
    d.downbeats = {0, 4, 8, 12};
    d.eight_counts = {0, 8};
    d.counts = eight_count_numbers(d.beats.size(), d.eight_counts);
    d.envelope = {0.0, 0.01, std::vector<double>(800, 0.5)};
    d.theta_dif_deg = {0.0, 0.1, std::vector<double>(80, 10.0)};
    d.symmetry_threshold_deg = 20.0;
    d.symmetric_runs = {{0.0, 3.0}};
    d.feet = {{"left", {{0.2, 0.6}}, {0.2}}, {"right", {{0.7, 1.1}}, {0.7}}};
    d.boundaries = {{0.25, 7, 0, {"eight_count"}}, {2.75, 82, 5, {"symmetry"}}, {4.25, 127, 8, {"eight_count", "footstep"}}};
    d.segments = {{0.25, 2.75, 7, 82, 5, ""}, {2.75, 4.25, 82, 127, 3, ""}, {4.25, 8.0, 127, 240, 7.5, ""}};
    d.skeleton.joint_names = {"Hips", "Head", "LeftHand"};
    d.skeleton.parents = {-1, 0, 0};
    d.skeleton.fps = 30.0;
    d.skeleton.frame_count = 2;
    d.skeleton.positions = {0, 1, 0, 0, 1.7f, 0, 0.5f, 1.2f, 0, 0.1f, 1, 0, 0.1f, 1.7f, 0, 0.6f, 1.3f, 0.2f};
    TruthLane t;
    t.times_s = {0.3, 6.0};
    t.matched = {true, false};
    t.predicted_matched = {true, false, false};
    t.tolerance_s = {0.25, 0.25};
    t.precision = 1.0 / 3;
    t.recall = 0.5;
    t.f1 = 0.4;
    t.tolerance_label = "±0.5 beat";
    d.truth = t;
    return d;
}

nlohmann::json data_block(const std::string& html) {
    const std::string open = "<script type=\"application/json\" id=\"report-data\">";
    const auto a = html.find(open);
    EXPECT_NE(a, std::string::npos);
    const auto b = html.find("</script>", a);
    return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

TEST(ReportHtml, IsOnePageThatLoadsNothingFromTheNetwork) {
    const std::string html = render_report_html(small_report());
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_EQ(count(html, "<script src"), 0u);
    EXPECT_EQ(count(html, "<link"), 0u);
    EXPECT_EQ(count(html, "@import"), 0u);
    // The only URL in it is the SVG namespace the script names its elements with. (No
    // std::regex: GCC 12 warns inside <regex> under the sanitizer build, and warnings fail it.)
    const std::string svg_ns = "http://www.w3.org/2000/svg";
    std::size_t urls = 0;
    for (auto p = html.find("://"); p != std::string::npos; p = html.find("://", p + 3)) {
        ++urls;
        const auto start = html.rfind("http", p);
        EXPECT_EQ(html.substr(start, svg_ns.size()), svg_ns) << "at " << p;
    }
    EXPECT_GE(urls, 1u);
    EXPECT_NE(html.find("default-src 'none'"), std::string::npos);
}

TEST(ReportHtml, CarriesTheBoundariesSegmentsAndCountsItWasGiven) {
    const auto j = data_block(render_report_html(small_report()));
    ASSERT_EQ(j["boundaries"].size(), 3u);
    EXPECT_DOUBLE_EQ(j["boundaries"][1]["t"].get<double>(), 2.75);
    EXPECT_EQ(j["boundaries"][2]["sources"], nlohmann::json({"eight_count", "footstep"}));
    EXPECT_EQ(j["segments"].size(), 3u);
    EXPECT_EQ(j["counts"][9].get<int>(), 2);
    EXPECT_EQ(j["audio"], "song.wav");
    EXPECT_EQ(j["truth"]["matched"], nlohmann::json({true, false}));
    EXPECT_DOUBLE_EQ(j["truth"]["f1"].get<double>(), 0.4);
}

TEST(ReportHtml, TheSkeletonDecodesBackToItsPositions) {
    const auto d = small_report();
    const auto sk = data_block(render_report_html(d))["skeleton"];
    const std::string bytes = base64_decode(sk["i16"].get<std::string>());
    ASSERT_EQ(bytes.size(), 2 * d.skeleton.positions.size());
    const double origin = sk["origin"], scale = sk["scale"];
    for (std::size_t i = 0; i < d.skeleton.positions.size(); ++i) {
        const auto lo = static_cast<unsigned char>(bytes[2 * i]), hi = static_cast<unsigned char>(bytes[2 * i + 1]);
        const auto q = static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
        EXPECT_NEAR(origin + scale * q, d.skeleton.positions[i], scale) << "value " << i;
    }
    EXPECT_EQ(sk["parents"], nlohmann::json({-1, 0, 0}));
    EXPECT_EQ(sk["frames"].get<int>(), 2);
}

TEST(ReportHtml, TextFromTheInputCannotCloseTheScriptOrInjectMarkup) {
    auto d = small_report();
    d.title = "</script><script>alert(1)</script>";
    d.segments[0].label = "<img src=x onerror=alert(1)>";
    const std::string html = render_report_html(d);
    EXPECT_EQ(count(html, "<script>alert"), 0u);
    EXPECT_EQ(count(html, "<img src=x"), 0u);
    EXPECT_EQ(data_block(html)["title"], d.title);  // still readable as data
}

TEST(ReportSvg, DrawsEveryBoundaryTruthMarkAndSegmentOfTheWindow) {
    const auto d = small_report();
    const std::string svg = render_timeline_svg(d);
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    EXPECT_EQ(count(svg, "class=\"boundary\""), 3u);
    EXPECT_EQ(count(svg, "class=\"segment\""), 3u);
    EXPECT_EQ(count(svg, "class=\"truth\""), 2u);
    EXPECT_NE(svg.find("F1 0.40"), std::string::npos);

    SvgOptions window;
    window.from_s = 2.0;
    window.to_s = 5.0;
    const std::string part = render_timeline_svg(d, window);
    EXPECT_EQ(count(part, "class=\"boundary\""), 2u);  // 2.75 and 4.25
    EXPECT_EQ(count(part, "class=\"truth\""), 0u);
}

TEST(ReportSvg, PlacesABoundaryAtItsTimeOnTheAxis) {
    auto d = small_report();
    d.boundaries = {{4.0, 120, 7, {"eight_count"}}};
    SvgOptions o;
    o.from_s = 0.0;
    o.to_s = 8.0;
    o.width_px = 1000;
    const std::string svg = render_timeline_svg(d, o);
    // Plot area: 118 px gutter, 14 px right margin -> 868 px for 8 s; 4 s is its middle.
    const std::string mark = "<g class=\"boundary\"><line x1=\"";
    const auto g = svg.find(mark);
    ASSERT_NE(g, std::string::npos);
    EXPECT_EQ(svg.substr(g + mark.size(), 6), "552.0\"");
}

TEST(ReportSvg, EscapesTheTitle) {
    auto d = small_report();
    d.title = "a <b> & c";
    EXPECT_NE(render_timeline_svg(d).find("a &lt;b&gt; &amp; c"), std::string::npos);
}

}  // namespace
}  // namespace choreoseg::report
