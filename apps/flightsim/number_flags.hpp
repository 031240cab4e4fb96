// Numbers on the command line are decimal. CLI11 converts with strtold and strtoll(…, 0), which
// also take hexadecimal (`--altitude 0x10` is 16 m, `0x1p4` too) and, for integers, octal
// (`--points 010` is 8): accepted silently, they are not what a reader of the command sees.
#pragma once

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace flightsim::cli {

// Adds to every numeric option of every command of `app` (added before this call) the check
// that a value CLI11 would convert is written as a decimal number ([+-]digits[.digits][e[+-]
// digits], no leading zero on an integer), or as nan or inf, which the commands' own range
// checks then refuse with the flag's legal range. Anything else keeps CLI11's own message.
void RequireDecimalNumbers(CLI::App& app);

// The check of a flag that must be > 0, its message as a person writes it ("must be > 0, got
// 0"; CLI11's PositiveNumber prints its bound as 309 digits).
const CLI::Validator& Positive();

}  // namespace flightsim::cli
