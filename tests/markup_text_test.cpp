// Names and descriptions from scenes, encoded for each place they go: URLs and HTML in check's
// index.html and bench's report.html, Markdown in report.md, and the terminal. A scene named
// `javascript:alert(1)` gives a relative link, a description with raw HTML or a table pipe stays
// text, and escape sequences in a scene's file name reach the terminal as visible \xNN.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/markup_text.h"
#include "core/terminal_text.h"
#include "eval/bench_report.h"
#include "eval/failure_index.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

const std::string kScriptName = "javascript:alert(1)";
const std::string kHtmlDescription = "<img src=x onerror=alert(1)> | [click](javascript:alert(2))\n# heading";

TEST(MarkupText, EachSinkHasItsEncoding) {
  EXPECT_EQ(urlPath(kScriptName + "/a b.png"), "javascript%3Aalert%281%29/a%20b.png");
  EXPECT_EQ(htmlText("<a href=\"x\">'&'</a>"), "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(markdownText(kHtmlDescription),
            "\\<img src=x onerror=alert\\(1\\)\\> \\| \\[click\\]\\(javascript:alert\\(2\\)\\) \\# heading");
  EXPECT_EQ(terminalText("a\x1b]0;title\x07z \xc2\x9b"
                         "31m \xc2\xb0 tab\there\r\n"),
            "a\\x1B]0;title\\x07z \\xC2\\x9B31m \xc2\xb0 tab\there\r\n");
}

// The 0xC2 that starts a C1 control's UTF-8 form is held back until the next byte says what it
// starts: C2 C2 9B is an ordinary C2 then an escaped C1, a C2 before a C0 control or at the end
// passes, and the runs of ordinary bytes between escapes come out whole and in order.
TEST(MarkupText, TerminalTextHoldsOnlyTheC2OfAC1Control) {
  EXPECT_EQ(terminalText("x\xc2\xc2\x9by"), "x\xc2\\xC2\\x9By");
  EXPECT_EQ(terminalText("\xc2\x1b["), "\xc2\\x1B[");
  EXPECT_EQ(terminalText("end \xc2"), "end \xc2");
  EXPECT_EQ(terminalText("\x7f\x7f ab \x01"
                         "cd"),
            "\\x7F\\x7F ab \\x01cd");
  EXPECT_EQ(terminalText(""), "");
}

// check's index.html for a failing result of a scene named like a script, its side-by-side
// picture in the scene's folder.
TEST(MarkupText, CheckIndexLinksAreRelativeWhateverTheSceneIsCalled) {
  TempDir dir;
  const std::string side = kScriptName + "/mine-side-by-side.png";
  dir.write(side, "png");
  nlohmann::ordered_json result = {
      {"scene", kScriptName}, {"mode", "<b>mine</b>"},       {"verdict", "fail"},
      {"pass", false},        {"message", kHtmlDescription}, {"images", {{"side_by_side", side}, {"actual", side}}}};
  nlohmann::ordered_json report = {{"run", {{"command", "texfilter check"}}}, {"results", {result}}};
  EXPECT_EQ(writeCheckIndex(dir.path(), report, "texfilter check --update"), 1u);
  const std::string html = readFile(dir / "index.html");
  EXPECT_EQ(html.find("=\"javascript:"), std::string::npos) << html;
  EXPECT_NE(html.find("href=\"javascript%3Aalert%281%29/mine-side-by-side.png\""), std::string::npos) << html;
  EXPECT_NE(html.find("src=\"javascript%3Aalert%281%29/mine-side-by-side.png\""), std::string::npos) << html;
  EXPECT_EQ(html.find("<img src=x"), std::string::npos) << html;
  EXPECT_EQ(html.find("<b>mine</b>"), std::string::npos) << html;
  EXPECT_NE(html.find("&lt;b&gt;mine&lt;/b&gt;"), std::string::npos) << html;
}

// Whether `needle` occurs in `md` other than right after a backslash (CommonMark's escape).
bool unescapedIn(const std::string& md, const std::string& needle) {
  for (size_t at = md.find(needle); at != std::string::npos; at = md.find(needle, at + 1))
    if (at == 0 || md[at - 1] != '\\') return true;
  return false;
}

TEST(MarkupText, BenchMarkdownKeepsNamesAndDescriptionsAsText) {
  SceneBench scene;
  scene.scene = kScriptName + "|x";
  scene.file = "/scenes/`x`.json";
  scene.description = kHtmlDescription;
  ModeResult mode;
  mode.name = "<script>m</script>";
  mode.pass = true;
  scene.modes.push_back(mode);
  BenchRunInfo info;
  info.pictures[scene.scene] = ScenePictures{};
  info.pictures[scene.scene].error_map = "pictures/" + kScriptName + "-error.png";
  const std::string md = benchMarkdown({scene}, info);
  EXPECT_FALSE(unescapedIn(md, "<img")) << md;
  EXPECT_FALSE(unescapedIn(md, "<script>")) << md;
  EXPECT_FALSE(unescapedIn(md, "(javascript")) << md;
  EXPECT_FALSE(unescapedIn(md, "|x")) << md;
  EXPECT_EQ(md.find("\n# heading"), std::string::npos) << md;
  EXPECT_NE(md.find("## javascript:alert\\(1\\)\\|x\n"), std::string::npos) << md;
  EXPECT_NE(md.find("(pictures/javascript%3Aalert%281%29-error.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("| \\<script\\>m\\</script\\> |"), std::string::npos) << md;
}

// End to end: a scene file whose name sets the terminal's title and colour renders, and what
// texfilter prints holds no ESC, BEL or CSI byte, but their visible escapes.
TEST(MarkupTextCli, EscapeSequencesInASceneNameReachTheTerminalEscaped) {
  TempDir dir;
  const std::string name =
      "title\x1b]0;pwned\x07red\x1b[31m\xc2\x9b"
      "1m";
  fs::path scene = dir.write(name + ".json", R"({"image": {"width": 16, "height": 16},
    "textures": {"t": {"pattern": "checkerboard", "size": [16, 16], "cells": 4}},
    "objects": [{"shape": "quad", "texture": "t"}], "filters": ["bilinear"]})");
  CommandResult r = runCli("render " + quoted(scene) + " -o " + quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\x07'), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\xc2\x9b"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("title\\x1B]0;pwned\\x07red\\x1B[31m\\xC2\\x9B1m"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tf::test
