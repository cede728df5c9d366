// Text bound for a terminal. A scene's name comes from its file name, and a mode's name, a
// texture's or a description from the scene: any of them can hold escape sequences that recolour
// the terminal, set its title or move the cursor. What texfilter prints goes through this: C0
// control characters other than newline, tab and carriage return (the progress bar's), DEL, and
// the C1 controls U+0080 to U+009F (U+009B is a CSI for some terminals) are written as visible
// \xNN escapes. texfilter itself prints no escape sequence.
#pragma once

#include <string>
#include <string_view>

namespace tf {

// `text` with those characters escaped.
std::string terminalText(std::string_view text);

// Puts std::cout, std::cerr and std::clog behind a filter that escapes them as terminalText
// does, for every print site at once (C stdio is not filtered: its callers use terminalText).
// Called once, at the start of main.
void escapeControlCharactersOnStandardStreams();

}  // namespace tf
