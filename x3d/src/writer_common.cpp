// What the XML and classic encoders share (writer_common.hpp).
#include "writer_common.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

#include "stride/x3d/writers.hpp"

namespace stride::x3d::detail {

namespace {

// Text written through a pointer into a string grown ahead of the writing, so a number costs no capacity check
// per character and no call to append (a scene's keys are some 200,000 numbers). The string is cut to what
// was written when the sink goes.
class TextSink {
 public:
  // `expected`: the bytes the text will likely take; the string grows by at least that much at a time.
  TextSink(std::string& out, std::size_t expected) : out_(out), used_(out.size()), step_(expected + 64) {
    out_.resize(used_ + step_);
  }
  ~TextSink() { out_.resize(used_); }
  TextSink(const TextSink&) = delete;
  TextSink& operator=(const TextSink&) = delete;

  // At least `n` writable bytes at the returned pointer; then wrote() with where the writing ended.
  char* room(std::size_t n) {
    if (out_.size() - used_ < n) out_.resize(used_ + std::max(n, step_));
    return out_.data() + used_;
  }
  void wrote(const char* end) { used_ = static_cast<std::size_t>(end - out_.data()); }
  void put(std::string_view text) {
    std::memcpy(room(text.size()), text.data(), text.size());
    used_ += text.size();
  }

 private:
  std::string& out_;
  std::size_t used_;
  std::size_t step_;
};

constexpr char digit_pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";
constexpr std::array<std::uint32_t, 10> powers_of_ten = {1,      10,      100,      1000,      10000,
                                                         100000, 1000000, 10000000, 100000000, 1000000000};

// Writes the digits of `magnitude` backwards so that they end at `end` (one digit at least); returns where
// they start.
char* put_integer_backwards(char* end, std::uint32_t magnitude) {
  while (magnitude >= 100) {
    end -= 2;
    std::memcpy(end, digit_pairs + 2 * (magnitude % 100), 2);
    magnitude /= 100;
  }
  if (magnitude >= 10) {
    end -= 2;
    std::memcpy(end, digit_pairs + 2 * magnitude, 2);
  } else {
    *--end = static_cast<char>('0' + magnitude);
  }
  return end;
}

// Decimal digits of `magnitude` (1 for 0), with no loop: the bit length times log10(2) (1233 / 4096) is the
// digit count or one less, and one comparison tells which. magnitude | 1 has the same digit count (the
// powers of ten above 1 are even) and makes 0 count as 1.
int digit_count(std::uint32_t magnitude) {
  const std::uint32_t odd = magnitude | 1u;
  const int bits = 32 - std::countl_zero(odd);
  const int guess = (bits * 1233) >> 12;
  return guess + (odd >= powers_of_ten[static_cast<std::size_t>(guess)] ? 1 : 0);
}

// Writes the `Count` (<= 9) lowest decimal digits of `x` at `at`, two at a time, each pair taken from `x` by
// its own division (by a constant: a multiplication), so that they are worked out side by side rather than
// one after the other as dividing by 100 again and again does.
template <int Count>
void put_low_digits(char* at, std::uint32_t x) {
  if constexpr (Count >= 2) {
    constexpr std::uint32_t below = powers_of_ten[Count - 2];
    std::memcpy(at, digit_pairs + 2 * ((x / below) % 100), 2);
    put_low_digits<Count - 2>(at + 2, x);
  } else if constexpr (Count == 1) {
    *at = static_cast<char>('0' + x % 10);
  }
}

// The most put_decimals writes at `at` (its text and the trailing zeros it writes over later): a sign and ten
// digits, or a sign, "0." and eight decimals.
constexpr std::size_t fixed_room = 16;

// Writes format_number's text of `value` at `at` with `Decimals` decimals (0 to 8), room for fixed_room
// bytes, and returns the end; nullptr when printf must write it. The value times 10^Decimals in a double is
// within half an ulp (under 2.4e-7 below 2^31) of the exact product, so away from a tie (a fraction of .5 +-
// 1e-6) it rounds to the integer printf's exact decimal rounding gives. Ties, large numbers and NaN take
// printf.
template <int Decimals>
char* put_decimals(char* at, double value) {
  static_assert(Decimals >= 0 && Decimals <= 8);
  constexpr std::uint32_t unit = powers_of_ten[Decimals];
  const double scaled = value * unit;  // 10^Decimals is exact in a double
  if (!(std::abs(scaled) < 2147483648.0)) return nullptr;
  const double size = std::abs(scaled);
  const auto whole = static_cast<std::uint32_t>(size);  // truncated, exactly
  const double fraction = size - whole;                 // exact
  if (std::abs(fraction - 0.5) < 1e-6) return nullptr;
  const std::uint32_t magnitude = whole + (fraction > 0.5 ? 1u : 0u);  // rounded to the nearest
  if (magnitude == 0) {
    *at = '0';
    return at + 1;
  }
  // The sign with no branch: in a list of rotations it is as often one as the other, and a mispredicted
  // branch cost about as much as the rest of the number.
  *at = '-';
  char* p = at + (scaled < 0 ? 1 : 0);
  const std::uint32_t integer = magnitude / unit, decimals = magnitude - integer * unit;
  if (integer < 10) {  // nearly always (rotations, keys, most positions)
    *p++ = static_cast<char>('0' + integer);
  } else {
    p += digit_count(integer);
    put_integer_backwards(p, integer);
  }
  if constexpr (Decimals > 0) {
    if (decimals == 0) return p;
    // The trailing zeros counted on their own, not from the digits: the text's end is where the next number
    // starts, and a loop the processor predicts (most numbers end in a digit other than 0) lets it go on at
    // once. The zeros are written, then written over by what follows.
    int significant = Decimals;
    for (std::uint32_t rest = decimals; rest % 10 == 0; rest /= 10) --significant;
    *p++ = '.';
    put_low_digits<Decimals>(p, decimals);
    return p + significant;
  }
  return p;
}

// The digits of `value` the slow way (exact decimal rounding of the binary value), trailing zeros dropped.
std::string_view number_printf(char (&text)[400], double value, int decimals) {
  const int length = std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string_view s(text, length > 0 ? std::min(static_cast<std::size_t>(length), sizeof text - 1) : 0);
  if (s.find('.') != std::string_view::npos) {
    while (!s.empty() && s.back() == '0') s.remove_suffix(1);
    if (!s.empty() && s.back() == '.') s.remove_suffix(1);
  }
  if (s == "-0" || s.empty()) s = "0";
  return s;
}

// Writes format_number's text of `value` at `at` (room for fixed_room bytes) when the fast path can, and
// returns the end; nullptr when printf must write it (9 decimals or more, and put_decimals' cases).
char* put_number_fast(char* at, double value, int decimals) {
  switch (decimals) {
    case 0:
      return put_decimals<0>(at, value);
    case 1:
      return put_decimals<1>(at, value);
    case 2:
      return put_decimals<2>(at, value);
    case 3:
      return put_decimals<3>(at, value);
    case 4:
      return put_decimals<4>(at, value);
    case 5:
      return put_decimals<5>(at, value);
    case 6:
      return put_decimals<6>(at, value);
    case 7:
      return put_decimals<7>(at, value);
    case 8:
      return put_decimals<8>(at, value);
    default:
      return nullptr;
  }
}

void put_number(TextSink& out, double value, int decimals) {
  if (char* end = put_number_fast(out.room(fixed_room), value, decimals)) {
    out.wrote(end);
    return;
  }
  char text[400];
  out.put(number_printf(text, value, decimals));
}

void put_integer(TextSink& out, std::int32_t value) {
  const auto magnitude = static_cast<std::uint32_t>(value < 0 ? -static_cast<std::int64_t>(value) : value);
  char text[16];
  char* start = put_integer_backwards(text + sizeof text, magnitude);
  if (value < 0) *--start = '-';
  out.put(std::string_view(start, static_cast<std::size_t>(text + sizeof text - start)));
}

void put_vec(TextSink& out, glm::dvec3 v, int decimals) {
  put_number(out, v.x, decimals);
  out.put(" ");
  put_number(out, v.y, decimals);
  out.put(" ");
  put_number(out, v.z, decimals);
}

void put_rotation(TextSink& out, const tree::Rotation& r) {
  put_vec(out, r.axis, 6);
  out.put(" ");
  put_number(out, r.angle, 6);
}

// The fast paths of put_number, put_integer, put_vec and put_rotation: the text written at `at` (room for
// fixed_room bytes a number and one between) and its end, or nullptr when a number needs printf.
char* put_integer_at(char* at, std::int32_t value) {
  const auto magnitude = static_cast<std::uint32_t>(value < 0 ? -static_cast<std::int64_t>(value) : value);
  *at = '-';
  char* const end = at + (value < 0 ? 1 : 0) + digit_count(magnitude);
  put_integer_backwards(end, magnitude);
  return end;
}
char* put_vec_at(char* at, const glm::dvec3& v, int decimals) {
  char* p = put_number_fast(at, v.x, decimals);
  if (!p) return nullptr;
  *p++ = ' ';
  p = put_number_fast(p, v.y, decimals);
  if (!p) return nullptr;
  *p++ = ' ';
  return put_number_fast(p, v.z, decimals);
}
char* put_rotation_at(char* at, const tree::Rotation& r) {
  char* p = put_vec_at(at, r.axis, 6);
  if (!p) return nullptr;
  *p++ = ' ';
  return put_number_fast(p, r.angle, 6);
}

// Writes `count` items joined by ", " (`comma`) or " ": `fast(at, i)` writes item i at `at` and returns its
// end (nullptr when it cannot), `slow(i)` writes it to the sink. Room is made for a batch of items at a
// time (`item_room` bytes an item at most, and its separator) and the items go through one pointer, so the
// end of the text stays in a register from number to number instead of going through the sink's fields.
template <typename Fast, typename Slow>
void put_list(TextSink& out, std::size_t count, bool comma, std::size_t item_room, Fast fast, Slow slow) {
  constexpr std::size_t batch = 64;
  for (std::size_t i = 0; i < count;) {
    const std::size_t last = std::min(count, i + batch);
    char* p = out.room((last - i) * (item_room + 2));
    bool needs_printf = false;
    for (; i < last; ++i) {
      char* item = p;
      if (i > 0) {
        *item = ',';
        item += comma ? 1 : 0;
        *item++ = ' ';
      }
      char* end = fast(item, i);
      if (!end) {
        needs_printf = true;
        break;
      }
      p = end;
    }
    out.wrote(p);
    if (needs_printf) {  // this item the slow way (anything it wrote past p is written over)
      if (i > 0) out.put(comma ? ", " : " ");
      slow(i);
      ++i;
    }
  }
}

// Bytes a value's text likely takes: numbers of up to 8 characters and their separators.
struct ExpectedBytes {
  std::size_t operator()(const tree::Numbers& n) const { return 11 * n.values.size(); }
  std::size_t operator()(const tree::Int32s& n) const { return 6 * n.values.size(); }
  std::size_t operator()(const tree::Vec3s& v) const { return 30 * v.values.size(); }
  std::size_t operator()(const tree::Rotations& r) const { return 40 * r.values.size(); }
  std::size_t operator()(const tree::Colours& c) const { return 18 * c.values.size(); }
  std::size_t operator()(const auto&) const { return 64; }
};

// Writes a value's text.
struct NumberText {
  TextSink& out;
  void operator()(bool) const {}
  void operator()(const std::string&) const {}
  void operator()(const tree::Strings&) const {}
  void operator()(const tree::Number& n) const { put_number(out, n.value, n.decimals); }
  void operator()(const tree::Vec3& v) const { put_vec(out, v.value, v.decimals); }
  void operator()(const tree::Rotation& r) const { put_rotation(out, r); }
  void operator()(const tree::Colour& c) const { put_vec(out, c.rgb, 3); }
  void operator()(const tree::Numbers& n) const {
    put_list(
        out, n.values.size(), false, fixed_room,
        [&](char* at, std::size_t i) { return put_number_fast(at, n.values[i], n.decimals); },
        [&](std::size_t i) { put_number(out, n.values[i], n.decimals); });
  }
  void operator()(const tree::Int32s& n) const {
    put_list(
        out, n.values.size(), false, fixed_room,
        [&](char* at, std::size_t i) { return put_integer_at(at, n.values[i]); },
        [&](std::size_t i) { put_integer(out, n.values[i]); });
  }
  void operator()(const tree::Vec3s& v) const {
    put_list(
        out, v.values.size(), true, 3 * (fixed_room + 1),
        [&](char* at, std::size_t i) { return put_vec_at(at, v.values[i], v.decimals); },
        [&](std::size_t i) { put_vec(out, v.values[i], v.decimals); });
  }
  void operator()(const tree::Rotations& r) const {
    put_list(
        out, r.values.size(), true, 4 * (fixed_room + 1),
        [&](char* at, std::size_t i) { return put_rotation_at(at, r.values[i]); },
        [&](std::size_t i) { put_rotation(out, r.values[i]); });
  }
  void operator()(const tree::Colours& c) const {
    put_list(
        out, c.values.size(), true, 3 * (fixed_room + 1),
        [&](char* at, std::size_t i) { return put_vec_at(at, c.values[i], 3); },
        [&](std::size_t i) { put_vec(out, c.values[i], 3); });
  }
};

}  // namespace

void append_number(std::string& out, double value, int decimals) {
  char fast[fixed_room];
  if (const char* end = put_number_fast(fast, value, decimals)) {
    out.append(fast, static_cast<std::size_t>(end - fast));
    return;
  }
  char text[400];
  out += number_printf(text, value, decimals);
}

void append_number_text(std::string& out, const tree::Value& value) {
  TextSink sink(out, std::visit(ExpectedBytes{}, value));
  std::visit(NumberText{sink}, value);
}

std::string number_text(const tree::Value& value) {
  std::string out;
  append_number_text(out, value);
  return out;
}

bool is_list(const tree::Value& value) {
  return std::holds_alternative<tree::Strings>(value) || std::holds_alternative<tree::Numbers>(value) ||
         std::holds_alternative<tree::Int32s>(value) || std::holds_alternative<tree::Vec3s>(value) ||
         std::holds_alternative<tree::Rotations>(value) || std::holds_alternative<tree::Colours>(value);
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

std::size_t expected_bytes(const Scene& scene) {
  std::size_t keys =
      scene.timelines.root.key.size() + scene.follow_position.key.size() + scene.follow_centre.key.size();
  for (const RotationTrack& track : scene.timelines.rotations) keys += track.key.size();
  return 64 * keys + 256 * 1024;
}

Error write_error(std::string message) { return Error::invalid_argument("", std::move(message)); }

stride::Status put(std::ostream& out, const std::string& text) {
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) return Error::io("", "the output stream failed");
  return Ok{};
}

}  // namespace stride::x3d::detail
