// The rig protocol's pure functions: CRC-8, framing of requests and
// replies, number text, dialect templates, line reassembly. Expected frames
// are written out by hand (CRCs from the derivation below or from an
// independent implementation, docs/rig-protocol.md's table), not produced by
// the code under test.
#include "line_assembler.hpp"
#include "physical_range.hpp"
#include "rig_dialect.hpp"
#include "rig_protocol.hpp"

#include <catch2/catch.hpp>

#include <clocale>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace aidrl::serial_rig;

namespace {

std::vector<PatternToken> pattern_of(const Dialect &d, Op op, std::size_t exchange = 0) {
  return d[op].exchanges.at(exchange).reply;
}

}  // namespace

TEST_CASE("serial_rig protocol: CRC-8/SMBUS check values", "[serial_rig][protocol]") {
  // The catalogue check value of CRC-8/SMBUS (poly 0x07, init 0, no
  // reflection, no final XOR).
  CHECK(crc8("123456789") == 0xF4);
  CHECK(crc8("") == 0x00);
  // "A" = 0x41 = 0100'0001, shifted left eight times, XOR 0x07 whenever a 1
  // falls off the top: 0x82, 0x03 (0x04 ^ 0x07), 0x06, 0x0C, 0x18, 0x30,
  // 0x60, 0xC0.
  CHECK(crc8("A") == 0xC0);
  // "1 ID": '1' 0x31 -> 0x97; ^' ' = 0xB7 -> 0x0C; ^'I' = 0x45 -> 0xDC;
  // ^'D' = 0x98 -> 0xC1 (each arrow is the eight-shift step above).
  CHECK(crc8("1 ID") == 0xC1);
  // Every single-bit error changes the CRC: flip each bit of a frame.
  const std::string payload = "OK 12 5.0000";
  for (std::size_t i = 0; i < payload.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::string damaged = payload;
      damaged[i] = static_cast<char>(damaged[i] ^ (1 << bit));
      CHECK(crc8(damaged) != crc8(payload));
    }
}

TEST_CASE("serial_rig protocol: request frames", "[serial_rig][protocol]") {
  CHECK(frame_request(Framing::sequenced, 1, "ID") == "1 ID *C1\n");
  CHECK(frame_request(Framing::sequenced, 12, "SET 5.0000") == "12 SET 5.0000 *C9\n");
  CHECK(frame_request(Framing::sequenced, 5, "GET") == "5 GET *54\n");
  CHECK(frame_request(Framing::sequenced, 1, "STOP") == "1 STOP *8E\n");
  CHECK(frame_request(Framing::sequenced, 9, "WDT 5000") == "9 WDT 5000 *78\n");
  CHECK(frame_request(Framing::plain, 9, "SET 5.0000") == "SET 5.0000\n");
}

TEST_CASE("serial_rig protocol: reply frames from the rig's side", "[serial_rig][protocol]") {
  CHECK(frame_ok(Framing::sequenced, 12, "5.0000") == "OK 12 5.0000 *68\n");
  CHECK(frame_ok(Framing::sequenced, 1, "") == "OK 1 *1A\n");
  CHECK(frame_ok(Framing::sequenced, 1, "AIDRL-TANK-RIG 1.0.0 2") == "OK 1 AIDRL-TANK-RIG 1.0.0 2 *4B\n");
  CHECK(frame_error(Framing::sequenced, 7, 1, "checksum") == "ERR 7 1 checksum *F1\n");
  CHECK(frame_ok(Framing::plain, 7, "2.5000") == "OK 2.5000\n");
  CHECK(frame_error(Framing::plain, 7, 3, "unknown command") == "ERR 3 unknown command\n");
}

TEST_CASE("serial_rig protocol: parsing replies", "[serial_rig][protocol]") {
  SECTION("a GET reply with values and a status word") {
    const ReplyLine r = parse_reply(Framing::sequenced, "OK 5 2.5000 1.7500 0021 *5C");
    REQUIRE(r.kind == ReplyKind::ok);
    CHECK(r.seq == 5);
    CHECK(r.tokens == std::vector<std::string>{"2.5000", "1.7500", "0021"});
  }
  SECTION("lower-case hex and Arduino's \\r\\n are accepted") {
    const ReplyLine r = parse_reply(Framing::sequenced, "OK 5 2.5000 1.7500 0021 *5c\r");
    CHECK(r.kind == ReplyKind::ok);
  }
  SECTION("an error reply") {
    const ReplyLine r = parse_reply(Framing::sequenced, "ERR 7 1 checksum *F1");
    REQUIRE(r.kind == ReplyKind::error);
    CHECK(r.seq == 7);
    CHECK(r.error_code == 1);
    CHECK(r.error_text == "checksum");
  }
  SECTION("a checksum mismatch is malformed and says so") {
    const ReplyLine r = parse_reply(Framing::sequenced, "OK 5 2.5001 1.7500 0021 *5C");
    CHECK(r.kind == ReplyKind::malformed);
    CHECK_THAT(r.problem, Catch::Contains("checksum mismatch"));
  }
  SECTION("framing damage is malformed") {
    for (const char *bad : {"OK 5 2.5000", "OK 5 2.5000 *5", "OK 5 2.5000 *ZZ", "OK 5 2.5000*5C", "",
                            "HELLO 5 *00", "OK x *00"})
      CHECK(parse_reply(Framing::sequenced, bad).kind == ReplyKind::malformed);
    // "OK 70000" has a valid CRC (computed here) but no 16-bit seq.
    const std::string big = "OK 70000";
    CHECK(parse_reply(Framing::sequenced, big + " *" + hex2(crc8(big))).kind == ReplyKind::malformed);
  }
  SECTION("plain framing keeps every token, OK included") {
    const ReplyLine r = parse_reply(Framing::plain, "OK 2.5 1.75 0021\r");
    REQUIRE(r.kind == ReplyKind::ok);
    CHECK(r.tokens == std::vector<std::string>{"OK", "2.5", "1.75", "0021"});
    const ReplyLine e = parse_reply(Framing::plain, "ERR 4 out of range");
    REQUIRE(e.kind == ReplyKind::error);
    CHECK(e.error_code == 4);
    CHECK(e.error_text == "out of range");
    CHECK(parse_reply(Framing::plain, "   ").kind == ReplyKind::malformed);
  }
}

TEST_CASE("serial_rig protocol: parsing requests on the rig's side", "[serial_rig][protocol]") {
  const RequestLine ok = parse_request(Framing::sequenced, "12 SET 5.0000 *C9");
  REQUIRE(ok.valid);
  CHECK(ok.seq == 12);
  CHECK(ok.tokens == std::vector<std::string>{"SET", "5.0000"});
  // A damaged request still yields its seq, so that the ERR can name it.
  const RequestLine bad = parse_request(Framing::sequenced, "12 SET 5.0001 *C9");
  CHECK_FALSE(bad.valid);
  CHECK(bad.error_code == rig_error::checksum);
  CHECK(bad.seq == 12);
  const RequestLine bare = parse_request(Framing::sequenced, "GET");
  CHECK_FALSE(bare.valid);
  CHECK(bare.error_code == rig_error::syntax);
  CHECK(bare.seq == 0);
  const RequestLine plain = parse_request(Framing::plain, "SET 5\r");
  REQUIRE(plain.valid);
  CHECK(plain.tokens == std::vector<std::string>{"SET", "5"});
}

TEST_CASE("serial_rig protocol: numbers on the wire ignore the C locale", "[serial_rig][protocol]") {
  CHECK(format_fixed(5.0, 4) == "5.0000");
  CHECK(format_fixed(2.22222, 4) == "2.2222");
  CHECK(format_fixed(-0.00001, 4) == "0.0000");  // no "-0.0000"
  CHECK(format_fixed(-1.5, 1) == "-1.5");
  // A host program in a comma locale must not change the frames.
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") != nullptr) {
    CHECK(format_fixed(5.25, 2) == "5.25");
    double v = 0.0;
    CHECK(parse_real("5.25", v));
    CHECK(v == 5.25);
    std::setlocale(LC_NUMERIC, "C");
  }
  double v = 0.0;
  CHECK(parse_real("+1.5", v));
  CHECK(v == 1.5);
  CHECK_FALSE(parse_real("1.5V", v));
  CHECK_FALSE(parse_real("nan", v));
  std::uint32_t s = 0;
  CHECK(parse_hex("8021", s));
  CHECK(s == 0x8021u);
  CHECK(parse_hex("0x0004", s));
  CHECK(s == 4u);
  CHECK_FALSE(parse_hex("12G", s));
  std::int64_t n = 0;
  CHECK(parse_integer("5000", n));
  CHECK(n == 5000);
  CHECK_FALSE(parse_integer("5.0", n));
}

TEST_CASE("serial_rig dialect: built-in dialects match their replies", "[serial_rig][protocol][dialect]") {
  const Dialect aidrl = make_dialect("aidrl");
  CHECK(aidrl.framing == Framing::sequenced);
  ReplyFields f;
  REQUIRE(match_reply(pattern_of(aidrl, Op::read_sensors), {"2.5000", "1.7500", "0021"}, f, nullptr));
  CHECK(*f.v1 == 2.5);
  CHECK(*f.v2 == 1.75);
  CHECK(*f.status == 0x21u);
  REQUIRE(match_reply(pattern_of(aidrl, Op::identify), {"AIDRL-TANK-RIG", "1.0.0", "2"}, f, nullptr));
  CHECK(*f.id == "AIDRL-TANK-RIG");
  CHECK(*f.fw == "1.0.0");
  CHECK(*f.channels == 2);
  CHECK(match_reply(pattern_of(aidrl, Op::stop), {}, f, nullptr));
  std::string why;
  CHECK_FALSE(match_reply(pattern_of(aidrl, Op::read_sensors), {"2.5", "1.75"}, f, &why));
  CHECK_THAT(why, Catch::Contains("expected 3"));
  CHECK_FALSE(match_reply(pattern_of(aidrl, Op::read_sensors), {"2.5", "x", "0"}, f, &why));
  CHECK_THAT(why, Catch::Contains("{v2}"));

  const Dialect plain = make_dialect("plain");
  CHECK(plain.framing == Framing::plain);
  ReplyFields g;
  CHECK(match_reply(pattern_of(plain, Op::set_pump), {"OK", "3.2500"}, g, nullptr));
  CHECK(*g.u == 3.25);
  CHECK_FALSE(match_reply(pattern_of(plain, Op::set_pump), {"NO", "3.2500"}, g, nullptr));
}

TEST_CASE("serial_rig dialect: request templates are filled", "[serial_rig][protocol][dialect]") {
  RequestValues v;
  v.u = 2.22222;
  v.ms = 5000;
  CHECK(fill_request("SET {u}", v) == "SET 2.2222");
  CHECK(fill_request("s{u_mv}", v) == "s2222");
  CHECK(fill_request("WDT {ms}", v) == "WDT 5000");
  CHECK(fill_request("GET", v) == "GET");
}

TEST_CASE("serial_rig dialect: templates for another firmware", "[serial_rig][protocol][dialect]") {
  // An Arduino-style firmware: "P<mV>" sets the pump and answers nothing,
  // two one-letter reads answer "a=<counts>" and "b=<counts>", no watchdog.
  std::array<TemplateText, kOpCount> t;
  t[static_cast<std::size_t>(Op::identify)] = {"-", ""};
  t[static_cast<std::size_t>(Op::set_pump)] = {"P{u_mv}", "-"};
  t[static_cast<std::size_t>(Op::read_sensors)] = {"a;b", "a={v1};b={v2}"};
  t[static_cast<std::size_t>(Op::stop)] = {"P0", "-"};
  t[static_cast<std::size_t>(Op::watchdog)] = {"-", ""};
  const Dialect d = make_dialect("plain", t);
  CHECK_FALSE(d[Op::identify].supported);
  CHECK_FALSE(d[Op::watchdog].supported);
  REQUIRE(d[Op::set_pump].exchanges.size() == 1);
  CHECK_FALSE(d[Op::set_pump].exchanges[0].expects_reply);
  REQUIRE(d[Op::read_sensors].exchanges.size() == 2);
  ReplyFields f;
  REQUIRE(match_reply(pattern_of(d, Op::read_sensors, 0), {"a=612"}, f, nullptr));
  REQUIRE(match_reply(pattern_of(d, Op::read_sensors, 1), {"b=540"}, f, nullptr));
  CHECK(*f.v1 == 612.0);
  CHECK(*f.v2 == 540.0);
  CHECK_FALSE(f.status.has_value());
  CHECK_FALSE(match_reply(pattern_of(d, Op::read_sensors, 0), {"b=540"}, f, nullptr));
}

TEST_CASE("serial_rig dialect: bad templates are refused naming the key", "[serial_rig][protocol][dialect]") {
  auto with = [](Op op, TemplateText text) {
    std::array<TemplateText, kOpCount> t;
    t[static_cast<std::size_t>(op)] = std::move(text);
    return make_dialect("aidrl", t);
  };
  CHECK_THROWS_WITH(with(Op::set_pump, {"SET {volts}", ""}),
                    Catch::Contains("cmd_set") && Catch::Contains("{volts}"));
  CHECK_THROWS_WITH(with(Op::set_pump, {"SET", ""}), Catch::Contains("cmd_set") && Catch::Contains("{u}"));
  CHECK_THROWS_WITH(with(Op::read_sensors, {"", "{v1} {status}"}),
                    Catch::Contains("reply_get") && Catch::Contains("{v2}"));
  CHECK_THROWS_WITH(with(Op::read_sensors, {"a;b", "{v1} {v2}"}),
                    Catch::Contains("cmd_get") && Catch::Contains("reply_get"));
  CHECK_THROWS_WITH(with(Op::read_sensors, {"", "{v1} {v1} {v2}"}), Catch::Contains("more than once"));
  CHECK_THROWS_WITH(with(Op::identify, {"", "{id}{fw}"}), Catch::Contains("at most one placeholder"));
  CHECK_THROWS_WITH(with(Op::set_pump, {"SET {u", ""}), Catch::Contains("without"));
  CHECK_THROWS_WITH(with(Op::read_sensors, {"-", ""}), Catch::Contains("cmd_get"));
  CHECK_THROWS_WITH(make_dialect("modbus"), Catch::Contains("dialect") && Catch::Contains("aidrl, plain"));
  // No "serial_rig:" of its own: the host prefixes where a message came from.
  CHECK_THROWS_WITH(make_dialect("modbus"),
                    "parameter 'dialect' = \"modbus\" is not a known dialect (aidrl, plain)");
  CHECK_THROWS_WITH(with(Op::set_pump, {"SET", ""}),
                    "parameter 'cmd_set' = \"SET\": must send the voltage as {u} or {u_mv}");
}

TEST_CASE("serial_rig protocol: partial lines are reassembled", "[serial_rig][protocol]") {
  LineAssembler a;
  std::string line;
  a.feed("OK 5 2.50");
  CHECK_FALSE(a.next(line));
  a.feed("00 1.7500 00");
  CHECK_FALSE(a.next(line));
  a.feed("21 *5C\nOK 6");
  REQUIRE(a.next(line));
  CHECK(line == "OK 5 2.5000 1.7500 0021 *5C");
  CHECK_FALSE(a.next(line));
  CHECK(a.pending_bytes() == 4);
  a.clear();
  CHECK(a.pending_bytes() == 0);
}

TEST_CASE("serial_rig protocol: over-long lines are dropped whole", "[serial_rig][protocol]") {
  LineAssembler a(16);
  std::string line;
  a.feed(std::string(40, 'x'));
  a.feed("still the same line\nOK 1 *1A\n");
  REQUIRE(a.next(line));
  CHECK(line == "OK 1 *1A");
  CHECK(a.overlong_lines() == 1);
  CHECK_FALSE(a.next(line));
}

TEST_CASE("serial_rig physical range: finite values within the tolerance only",
          "[serial_rig][protocol][range]") {
  const PhysicalRange r{0.0, 10.0, 1.0};
  CHECK(r.lowest() == -1.0);
  CHECK(r.highest() == 11.0);
  CHECK(r.admits(0.0));
  CHECK(r.admits(10.0));
  CHECK(r.admits(-1.0));  // the ends of the widened range are inside
  CHECK(r.admits(11.0));
  CHECK_FALSE(r.admits(-1.000001));
  CHECK_FALSE(r.admits(11.000001));
  CHECK_FALSE(r.admits(1e300));
  CHECK_FALSE(r.admits(-1e300));
  CHECK_FALSE(r.admits(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(r.admits(std::numeric_limits<double>::infinity()));
  CHECK_FALSE(r.admits(-std::numeric_limits<double>::infinity()));
  const PhysicalRange exact{0.0, 10.0, 0.0};
  CHECK(exact.admits(10.0));
  CHECK_FALSE(exact.admits(std::nextafter(10.0, 11.0)));
}
