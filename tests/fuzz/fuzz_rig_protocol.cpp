// Fuzz target: the serial rig's line protocol as the driver and the
// emulator parse it. The input is the byte stream a serial read returns:
// it is reassembled into lines (LineAssembler, fed in uneven fragments as
// a USB bridge delivers them) and every line is taken apart as a reply and
// as a request in both framings, and matched against the reply templates of
// both built-in dialects. Nothing here may throw; a line that parses as an
// intact sequenced reply must carry a valid checksum, so re-framing its
// contents gives a line that parses the same.
#include "fuzz_target.hpp"

#include "line_assembler.hpp"
#include "rig_dialect.hpp"
#include "rig_protocol.hpp"

#include <cmath>
#include <string>
#include <string_view>

namespace {

using namespace aidrl::serial_rig;

const Dialect &dialect(Framing framing) {
  static const Dialect sequenced = make_dialect("aidrl");
  static const Dialect plain = make_dialect("plain");
  return framing == Framing::sequenced ? sequenced : plain;
}

std::string join(const std::vector<std::string> &tokens) {
  std::string out;
  for (const std::string &t : tokens) out += (out.empty() ? "" : " ") + t;
  return out;
}

// An intact sequenced OK reply re-framed from its parts parses to the same
// parts: what the driver accepted is exactly what a rig could have sent.
void check_reframed_ok(const ReplyLine &reply) {
  const std::string line = frame_ok(Framing::sequenced, reply.seq, join(reply.tokens));
  const ReplyLine again = parse_reply(Framing::sequenced, std::string_view(line).substr(0, line.size() - 1));
  FUZZ_CHECK(again.kind == ReplyKind::ok);
  FUZZ_CHECK(again.seq == reply.seq);
  FUZZ_CHECK(again.tokens == reply.tokens);
}

void parse_line(const std::string &line) {
  for (Framing framing : {Framing::sequenced, Framing::plain}) {
    const ReplyLine reply = parse_reply(framing, line);
    if (reply.kind == ReplyKind::malformed) {
      FUZZ_CHECK(!reply.problem.empty());
    } else if (reply.kind == ReplyKind::ok) {
      for (const std::string &t : reply.tokens) FUZZ_CHECK(!t.empty());
      if (framing == Framing::sequenced) check_reframed_ok(reply);
      for (const CommandFormat &command : dialect(framing).commands)
        for (const Exchange &exchange : command.exchanges) {
          ReplyFields fields;
          std::string why;
          if (!match_reply(exchange.reply, reply.tokens, fields, &why)) FUZZ_CHECK(!why.empty());
          if (fields.v1) FUZZ_CHECK(std::isfinite(*fields.v1));
          if (fields.v2) FUZZ_CHECK(std::isfinite(*fields.v2));
          if (fields.u) FUZZ_CHECK(std::isfinite(*fields.u));
        }
    }
    const RequestLine request = parse_request(framing, line);
    if (!request.valid) FUZZ_CHECK(request.error_code != 0);
  }
  (void)printable(line);
  for (const std::string &token : split_tokens(line)) {
    FUZZ_CHECK(!token.empty());
    double real = 0;
    std::int64_t integer = 0;
    std::uint32_t word = 0;
    if (parse_real(token, real)) FUZZ_CHECK(std::isfinite(real));
    (void)parse_integer(token, integer);
    (void)parse_hex(token, word);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char *>(data), size);
  LineAssembler assembler(512);
  // Fragments of 1, 2, 3, ... 7 bytes, then again: reads end anywhere.
  std::size_t fragment = 1;
  for (std::size_t pos = 0; pos < bytes.size(); pos += fragment, fragment = fragment % 7 + 1) {
    assembler.feed(bytes.substr(pos, fragment));
    for (std::string line; assembler.next(line);) {
      FUZZ_CHECK(line.size() <= 512);
      FUZZ_CHECK(line.find('\n') == std::string::npos);
      parse_line(line);
    }
  }
  return 0;
}
