// The escaping of terminal_text.h, as a function and as a stream filter.
#include "core/terminal_text.h"

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <streambuf>

namespace tf {

namespace {

bool isC0OrDel(uint8_t c) { return (c < 0x20 && c != '\n' && c != '\t' && c != '\r') || c == 0x7F; }

std::string escaped(uint8_t c) {
  char text[8];
  std::snprintf(text, sizeof(text), "\\x%02X", c);
  return text;
}

// Escapes `text`, where `*pending_c2` says the byte before it was a 0xC2 not yet written (the
// first byte of every C1 control's UTF-8 form) and is left saying so for the next piece. `emit`
// gets the output in pieces: each run of bytes that pass unchanged is one piece.
template <typename Emit>
void escapeInto(std::string_view text, bool* pending_c2, Emit&& emit) {
  static constexpr char kC2 = char(0xC2);
  size_t run = 0;  // where the bytes not yet emitted start
  auto emitRunUpTo = [&](size_t end) {
    if (end > run) emit(text.substr(run, end - run));
    run = end + 1;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const uint8_t c = uint8_t(text[i]);
    if (*pending_c2) {
      *pending_c2 = false;
      if (c >= 0x80 && c <= 0x9F) {
        emit(escaped(0xC2));
        emit(escaped(c));
        run = i + 1;
        continue;
      }
      emit(std::string_view(&kC2, 1));  // an ordinary character's first byte; this one starts the run
    }
    if (c == 0xC2) {
      emitRunUpTo(i);
      *pending_c2 = true;
    } else if (isC0OrDel(c)) {
      emitRunUpTo(i);
      emit(escaped(c));
    }
  }
  if (run < text.size()) emit(text.substr(run));
}

// A streambuf that escapes what is written through it and passes it on to `target`.
class EscapingBuffer : public std::streambuf {
 public:
  explicit EscapingBuffer(std::streambuf* target) : target_(target) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    bool ok = true;
    escapeInto(std::string_view(s, size_t(n)), &pending_c2_, [&](std::string_view piece) {
      ok = ok && target_->sputn(piece.data(), std::streamsize(piece.size())) == std::streamsize(piece.size());
    });
    return ok ? n : 0;
  }
  int sync() override {
    // A flush between a character's two bytes does not happen in practice; a lone 0xC2 goes out.
    if (pending_c2_) {
      pending_c2_ = false;
      target_->sputc(char(0xC2));
    }
    return target_->pubsync();
  }

 private:
  std::streambuf* target_;
  bool pending_c2_ = false;
};

}  // namespace

std::string terminalText(std::string_view text) {
  std::string out;
  bool pending_c2 = false;
  escapeInto(text, &pending_c2, [&](std::string_view piece) { out += piece; });
  if (pending_c2) out += char(0xC2);
  return out;
}

void escapeControlCharactersOnStandardStreams() {
  // Never freed: the streams are flushed at exit, after static objects are destroyed.
  for (std::ostream* stream : {&std::cout, &std::cerr, &std::clog}) stream->rdbuf(new EscapingBuffer(stream->rdbuf()));
}

}  // namespace tf
