// The writers' list text (writer_common.hpp, shared by the X3D and VRML97 encoders): each list is its numbers
// as format_number writes them one at a time, joined by " " (numbers, integers, within an item) and ", "
// (between vectors, rotations, colours). The lists are written in batches through one pointer, with the
// numbers printf must write (ties, large values, NaN) taken the slow way in the middle of a batch: random
// lists longer than a batch, with such values scattered through them, check both ways join up.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../../x3d/src/writer_common.hpp"
#include "stride/x3d/writers.hpp"

namespace stride::x3d {
namespace {

struct Values {
  std::mt19937_64 random{613};
  // Mostly the scenes' numbers (within +-4), some of any magnitude, and now and then one printf writes.
  double next() {
    const double unusual[] = {0.5, -2.5, 1e12, -3e15, 2147483648.0, std::numeric_limits<double>::quiet_NaN(),
                              0.0, -0.0, 1e-9};
    const int kind = std::uniform_int_distribution<int>(0, 19)(random);
    if (kind == 0)
      return unusual[std::uniform_int_distribution<std::size_t>(0, std::size(unusual) - 1)(random)];
    if (kind == 1) return std::uniform_real_distribution<double>(-1, 1)(random) * 1e7;
    return std::uniform_real_distribution<double>(-4, 4)(random);
  }
  glm::dvec3 vec() { return {next(), next(), next()}; }
};

template <class Item>
std::string joined(std::size_t count, const char* separator, Item item) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out += (i ? separator : "") + item(i);
  return out;
}

std::string vec_text(const glm::dvec3& v, int decimals) {
  return format_number(v.x, decimals) + " " + format_number(v.y, decimals) + " " +
         format_number(v.z, decimals);
}

TEST(NumberText, ListsAreTheirNumbersJoined) {
  Values values;
  for (int round = 0; round < 200; ++round) {
    const std::size_t count = 1 + round * 3 % 301;  // up to several batches of 64
    const int decimals = 3 + round % 7;             // 3 to 9 (9 always through printf)
    tree::Numbers numbers{{}, decimals};
    tree::Int32s integers;
    tree::Vec3s vectors{{}, decimals};
    tree::Rotations rotations;
    tree::Colours colours;
    std::uniform_int_distribution<std::int32_t> any_int(std::numeric_limits<std::int32_t>::min(),
                                                        std::numeric_limits<std::int32_t>::max());
    for (std::size_t i = 0; i < count; ++i) {
      numbers.values.push_back(values.next());
      const std::int32_t pick = any_int(values.random);
      integers.values.push_back(i % 3 == 0 ? pick : i % 3 == 1 ? pick % 1000 : 0);
      vectors.values.push_back(values.vec());
      rotations.values.push_back({values.vec(), values.next()});
      colours.values.push_back(values.vec());
    }
    EXPECT_EQ(detail::number_text(numbers),
              joined(count, " ", [&](std::size_t i) { return format_number(numbers.values[i], decimals); }));
    EXPECT_EQ(detail::number_text(integers),
              joined(count, " ", [&](std::size_t i) { return std::to_string(integers.values[i]); }));
    EXPECT_EQ(detail::number_text(vectors),
              joined(count, ", ", [&](std::size_t i) { return vec_text(vectors.values[i], decimals); }));
    EXPECT_EQ(detail::number_text(rotations), joined(count, ", ", [&](std::size_t i) {
                return vec_text(rotations.values[i].axis, 6) + " " +
                       format_number(rotations.values[i].angle, 6);
              }));
    EXPECT_EQ(detail::number_text(colours),
              joined(count, ", ", [&](std::size_t i) { return vec_text(colours.values[i], 3); }));
  }
}

}  // namespace
}  // namespace stride::x3d
