// A miniature core source for check_plant_neutral_selftest.cmake: lines 7,
// 8, 9, 10 and 14 break the rule; the rest must pass.
/* A block comment may quote "x2 [cm]" and a tank,
   over several lines: "5 V" */
#include <string>
// Comments in core may use the double tank as an example: 2, 6, 9, 4, 1 cm.
const char *kLevel = "level in cm";
const char *kPump = "pump at 5 V; full";
const char *kPlant = "plugin = \"double_tank\"";
const char *kTrack = "[2, 6, 9, 4, 1]";
const char *kFine = "cmake VERSION %V tanker x2 [unit] http://a/b";
const char kQuote = '"';
const char *kAfter = kQuote == '"' ? "fine" : "also fine";  // a comment after code: " cm
const char *kEscaped = "ends in\ncm";
