// stride::files (x3d/files/include/stride/files/files.hpp): the bounded read and the atomic writer. A failed
// write leaves nothing behind and an existing file as it was; a read never takes more than its bound.
#include "stride/files/files.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "stride/files/number_text.hpp"

namespace {

namespace fs = std::filesystem;
using namespace stride;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("stride-files-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(WriteFileAtomically, WritesEveryByteAndReplacesAnExistingFileWhole) {
  const fs::path dir = fresh_dir("write");
  const fs::path path = dir / "out.txt";
  std::string bytes(200000, 'a');
  bytes[7] = '\0';  // binary content goes through as it is
  ASSERT_TRUE(files::write_file_atomically(path.string(), bytes).ok());
  EXPECT_EQ(read_all(path), bytes);
  ASSERT_TRUE(files::write_file_atomically(path.string(), "short").ok());
  EXPECT_EQ(read_all(path), "short");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"out.txt"});  // no temporary file left
}

TEST(WriteFileAtomically, GivesTheFileThePermissionsOfANewFile) {
  const fs::path dir = fresh_dir("mode");
  const mode_t mask = ::umask(022);
  ASSERT_TRUE(files::write_file_atomically((dir / "f").string(), "x").ok());
  ::umask(mask);
  struct stat info {};
  ASSERT_EQ(::stat((dir / "f").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);  // not mkstemp's private 0600
}

TEST(WriteFileAtomically, AFailureLeavesNothingAndTheExistingFileAsItWas) {
  const fs::path dir = fresh_dir("fail");
  const fs::path existing = dir / "existing.txt";
  { std::ofstream(existing) << "precious"; }
  fs::create_directory(dir / "a-dir");
  for (const fs::path& path : {dir / "a-dir", dir / "missing" / "o.txt", existing / "o.txt"}) {
    auto status = files::write_file_atomically(path.string(), "new");
    ASSERT_FALSE(status.ok()) << path;
    EXPECT_EQ(status.error().kind, ErrorKind::io) << status.error().message;
    EXPECT_EQ(status.error().message.rfind(path.string() + ": cannot ", 0), 0u) << status.error().message;
  }
  EXPECT_FALSE(files::write_file_atomically("", "new").ok());
  EXPECT_EQ(read_all(existing), "precious");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a-dir", "existing.txt"}));
  EXPECT_TRUE(fs::is_empty(dir / "a-dir"));
}

TEST(ReadFile, ReadsUpToTheBoundAndRefusesMore) {
  const fs::path dir = fresh_dir("read");
  const fs::path path = dir / "f.xml";
  { std::ofstream(path, std::ios::binary) << std::string(100, 'x'); }
  auto whole = files::read_file(path.string(), 100, "world file");
  ASSERT_TRUE(whole.ok()) << whole.error().message;
  EXPECT_EQ(whole->size(), 100u);
  auto over = files::read_file(path.string(), 99, "world file");
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.error().kind, ErrorKind::invalid_argument);
  EXPECT_EQ(over.error().message,
            path.string() + ": the file is larger than 99 bytes, the most a world file may be");
}

TEST(ReadFile, MissingFilesAndDirectoriesAreIoErrorsNamingThePath) {
  const fs::path dir = fresh_dir("read-fail");
  auto missing = files::read_file((dir / "missing.xml").string(), 100, "world file");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::io);
  EXPECT_EQ(
      missing.error().message.rfind((dir / "missing.xml").string() + ": cannot open the world file (", 0), 0u)
      << missing.error().message;
  auto directory = files::read_file(dir.string(), 100, "world file");
  ASSERT_FALSE(directory.ok());
  EXPECT_EQ(directory.error().kind, ErrorKind::io);
  EXPECT_EQ(directory.error().message, dir.string() + ": cannot read the world file");
}

// fixed and general give printf's bytes (the outputs were written with snprintf before), in any locale.
TEST(NumberText, MatchesPrintf) {
  const double values[] = {0,
                           -0.0,
                           0.125,
                           1.25,
                           -0.04,
                           2.5,
                           1e-7,
                           123456789.0,
                           0.65,
                           1e300,
                           -1e-300,
                           35.0000000000007,
                           std::numeric_limits<double>::infinity()};
  for (double v : values) {
    for (int decimals : {0, 1, 2, 3}) {
      char expected[512];
      std::snprintf(expected, sizeof expected, "%.*f", decimals, v);
      EXPECT_EQ(files::fixed(v, decimals), expected) << v << " " << decimals;
    }
    for (int significant : {3, 6, 12}) {
      char expected[64];
      std::snprintf(expected, sizeof expected, "%.*g", significant, v);
      EXPECT_EQ(files::general(v, significant), expected) << v << " " << significant;
    }
  }
  EXPECT_EQ(files::general(0.65), "0.65");
  EXPECT_EQ(files::fixed(1.0 / 3, 3), "0.333");
}

// json_string escapes exactly what JSON requires: quote, backslash and the control characters, so every
// byte string reads back as itself (checked here by undoing the escapes).
TEST(NumberText, JsonStringEscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(files::json_string(""), "\"\"");
  EXPECT_EQ(files::json_string("a \"b\" c\\d"), "\"a \\\"b\\\" c\\\\d\"");
  EXPECT_EQ(files::json_string("tab\tnew\nline\x1f"), "\"tab\\u0009new\\u000aline\\u001f\"");
  EXPECT_EQ(files::json_string("caf\xc3\xa9 </script>"), "\"caf\xc3\xa9 </script>\"");
  std::string every_byte;
  for (int c = 1; c < 256; ++c) every_byte += static_cast<char>(c);
  const std::string literal = files::json_string(every_byte);
  std::string decoded;
  for (std::size_t i = 1; i + 1 < literal.size(); ++i) {
    if (literal[i] != '\\') {
      ASSERT_GE(static_cast<unsigned char>(literal[i]), 0x20) << "unescaped control character at " << i;
      ASSERT_NE(literal[i], '"') << "unescaped quote at " << i;
      decoded += literal[i];
    } else if (literal[i + 1] == 'u') {
      decoded += static_cast<char>(std::stoi(literal.substr(i + 2, 4), nullptr, 16));
      i += 5;
    } else {
      decoded += literal[++i];
    }
  }
  EXPECT_EQ(decoded, every_byte);
}

}  // namespace
