// Hostile input, end to end: the real `stride` binary (STRIDE_BINARY) run on the bad-input corpus in
// tests/cli/hostile_inputs/ (one world file per case, listed in `hostile_worlds` below), on worlds generated
// at test time (a million features, deep nesting, a file over the size limit, 100000 features at the limit, a
// height field over its point limit),
// on paths that are not files, and on bad command lines (`hostile_commands`). Each case must:
//   - end by itself within its timeout (a hang fails) and never by a signal (a crash fails; under the
//   sanitizer
//     build ASan/UBSan reports are turned into aborts by tools/sanitize.sh, and their text is checked too);
//   - exit 2 for bad usage or a bad world, 1 for I/O;
//   - say what is wrong on stderr: the file and line ("FILE:LINE:") where one applies, and the field;
//   - leave nothing behind: no output file, no temporary file, and an existing output file byte-for-byte as
//   it
//     was; never print the contents of a local file an entity points at.
// Tests run as root in CI, so a read-only directory is writable for them; unwritable outputs are made instead
// with a parent that is a regular file, a directory under /proc, a missing directory, a name over NAME_MAX,
// and an output path that is an existing directory.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"

namespace {

using stride::cli_testing::read_all;

namespace fs = std::filesystem;

const fs::path hostile_dir = fs::path(STRIDE_SOURCE_DIR) / "tests/cli/hostile_inputs";
const fs::path flat_world = fs::path(STRIDE_SOURCE_DIR) / "worlds/flat.xml";
const std::string precious = "precious bytes\n\x01\x02 keep me\n";

void write_all(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// Seconds a case may take: generous, since the sanitizer build is several times slower.
double timeout_scale() {
  const char* scale = std::getenv("STRIDE_TEST_TIMEOUT_SCALE");
  return scale ? std::max(1.0, std::atof(scale)) : 1.0;
}

struct Outcome {
  int code = -1;      // exit status, -1 when it did not exit
  int signal = 0;     // the signal that ended it, 0 if none
  bool hung = false;  // killed at the timeout
  double seconds = 0;
  std::string out, err;
};

// Runs the binary with `args` in `dir`, stdout and stderr to files, killed after `timeout` seconds.
Outcome run_stride(const std::vector<std::string>& args, const fs::path& dir, double timeout) {
  const fs::path out_path = dir.parent_path() / (dir.filename().string() + ".stdout");
  const fs::path err_path = dir.parent_path() / (dir.filename().string() + ".stderr");
  std::vector<std::string> argv_text{STRIDE_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out_fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out_fd < 0 || err_fd < 0 || ::chdir(dir.c_str()) != 0) ::_exit(127);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  Outcome run;
  int status = 0;
  const double limit = timeout * timeout_scale();
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == pid) break;
    if (run.seconds > limit) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      run.hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!run.hung && WIFEXITED(status)) run.code = WEXITSTATUS(status);
  if (!run.hung && WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  run.out = read_all(out_path);
  run.err = read_all(err_path);
  fs::remove(out_path);
  fs::remove(err_path);
  return run;
}

fs::path fresh_dir(const std::string& name) {
  std::string clean = name;
  for (char& c : clean) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '-';
  }
  const fs::path dir = fs::temp_directory_path() / ("stride-hostile-" + std::to_string(::getpid())) / clean;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string describe(const std::vector<std::string>& args, const Outcome& run) {
  std::string text = "stride";
  for (const auto& a : args) text += " '" + (a.size() > 200 ? a.substr(0, 200) + "...'" : a + "'");
  text += "\n  exit " + std::to_string(run.code) + ", signal " + std::to_string(run.signal) +
          (run.hung ? ", HUNG (killed at the timeout)" : "") + ", " + std::to_string(run.seconds) + " s\n";
  text += "  stderr: " + run.err.substr(0, 2000);
  return text;
}

// What every hostile run must satisfy, whatever the case.
void expect_clean_failure(const std::vector<std::string>& args, const Outcome& run, int code) {
  EXPECT_FALSE(run.hung) << describe(args, run);
  EXPECT_EQ(run.signal, 0) << describe(args, run);
  EXPECT_EQ(run.code, code) << describe(args, run);
  EXPECT_FALSE(run.err.empty()) << "no message: " << describe(args, run);
  for (const char* sanitizer : {"AddressSanitizer", "LeakSanitizer", "runtime error:", "UndefinedBehavior"}) {
    EXPECT_EQ(run.err.find(sanitizer), std::string::npos) << describe(args, run);
  }
  // A failure prints nothing but messages to stdout (no half a table).
  EXPECT_TRUE(run.out.empty()) << describe(args, run) << "\n  stdout: " << run.out.substr(0, 500);
}

// The contents of /etc/passwd must never be read into a message.
void expect_no_leak(const std::vector<std::string>& args, const Outcome& run) {
  EXPECT_EQ(run.err.find("root:x:0:0"), std::string::npos) << describe(args, run);
  EXPECT_EQ(run.err.find("/bin/bash"), std::string::npos) << describe(args, run);
  EXPECT_EQ(run.err.find("nologin"), std::string::npos) << describe(args, run);
}

// ---------------------------------------------------------------------------------------------------------------
// The corpus of bad world files.

struct HostileWorld {
  const char* file;
  int code;              // exit code
  int line;              // the line the message names ("FILE:LINE:"), 0: only the file ("FILE:")
  const char* mentions;  // a word the message contains (the field, the value or what is wrong)
};

// Classes (counts): malformed and truncated XML (18: 01-18, incl. invalid UTF-8, a NUL byte, an XInclude of
// /etc/passwd), wrong root (3: 19-21), unknown elements, attributes and order (5: 22-26), wrong types (10:
// 27-36), empty terrain (3: 37-39), negative, zero, NaN, infinite, huge and denormal values (25: 40-64, incl.
// the 100 km extent and the million-segment limit), goal and route (6: 65-70), overlapping features (1: 71),
// DOCTYPE and entities (5: 72-76: billion laughs, external entities to /etc/passwd, a DOCTYPE to a web
// address), XML 1.1 control characters (1: 77), paths (18: 78-95: fewer than two points, repeated, NaN,
// infinite and huge points, a path longer than its terrain, a corner on stairs, a corner that turns back, a
// negative or too small corner radius, a radius whose corners do not fit, a point without y or with an unknown
// attribute, out of order, twice, a route and a goal off the path).
const HostileWorld hostile_worlds[] = {
    {"01-truncated-in-attribute.xml", 2, 4, "attribute"},
    {"02-truncated-after-root.xml", 2, 5, "Premature end of data"},
    {"03-empty-file.xml", 2, 1, "empty"},
    {"04-only-whitespace.xml", 2, 4, "Start tag expected"},
    {"05-only-declaration.xml", 2, 2, "Start tag expected"},
    {"06-mismatched-tags.xml", 2, 5, "mismatch"},
    {"07-two-roots.xml", 2, 7, "Extra content"},
    {"08-garbage-after-root.xml", 2, 7, "Extra content"},
    {"09-binary-garbage.xml", 2, 1, "Start tag expected"},
    {"10-invalid-utf8-attribute.xml", 2, 2, "UTF-8"},
    {"11-invalid-utf8-comment.xml", 2, 3, "0xD800"},
    {"12-unknown-encoding.xml", 2, 1, "x-no-such-encoding"},
    {"13-nul-byte.xml", 2, 4, "flat"},
    {"14-bare-ampersand.xml", 2, 2, "EntityRef"},
    {"15-undefined-entity.xml", 2, 2, "nosuch"},
    {"16-duplicate-attribute.xml", 2, 4, "length redefined"},
    {"17-text-in-terrain.xml", 2, 3, "Character content"},
    {"18-xinclude-local-file.xml", 2, 3, "XInclude"},
    {"19-root-x3d.xml", 2, 2, "X3D"},
    {"20-root-in-namespace.xml", 2, 2, "not-stride"},
    {"21-root-terrain.xml", 2, 2, "terrain"},
    {"22-unknown-top-element.xml", 2, 3, "camera"},
    {"23-unknown-body-attribute.xml", 2, 3, "height"},
    {"24-unknown-feature-attribute.xml", 2, 4, "colour"},
    {"25-route-before-terrain.xml", 2, 3, "route"},
    {"26-two-terrains.xml", 2, 6, "terrain"},
    {"27-length-word.xml", 2, 4, "four"},
    {"28-count-fraction.xml", 2, 5, "count"},
    {"29-count-negative.xml", 2, 5, "count"},
    {"30-count-overflow.xml", 2, 5, "count"},
    {"31-lookahead-word.xml", 2, 3, "lookahead"},
    {"32-boolean-word.xml", 2, 3, "reuseFeasibility"},
    {"33-points-letters.xml", 2, 4, "points"},
    {"34-empty-value.xml", 2, 4, "length"},
    {"35-comma-decimal.xml", 2, 4, "1,5"},
    {"36-hex-number.xml", 2, 4, "0x10"},
    {"37-terrain-self-closed.xml", 2, 3, "terrain"},
    {"38-no-terrain.xml", 2, 2, "terrain"},
    {"39-terrain-only-a-step.xml", 2, 3, "no length"},
    {"40-zero-length.xml", 2, 4, "length"},
    {"41-negative-length.xml", 2, 4, "length"},
    {"42-negative-gap.xml", 2, 5, "gap"},
    {"43-zero-block-height.xml", 2, 5, "height"},
    {"44-zero-tread.xml", 2, 5, "tread"},
    {"45-nan-lowercase.xml", 2, 4, "nan"},
    {"46-minus-infinity.xml", 2, 5, "rise"},
    {"47-huge-length.xml", 2, 4, "too large"},
    {"48-overflowing-length.xml", 2, 4, "out of range"},
    {"49-huge-start.xml", 2, 3, "start"},
    {"50-denormal-length.xml", 2, 2, "from"},
    {"51-zero-thigh.xml", 2, 3, "thigh"},
    {"52-negative-shank.xml", 2, 3, "shank"},
    {"53-huge-speed.xml", 2, 3, "speed"},
    {"54-knee-min-negative.xml", 2, 3, "kneeMin"},
    {"55-zero-resolution.xml", 2, 3, "resolution"},
    {"56-zero-node-budget.xml", 2, 3, "nodeBudget"},
    {"57-zero-time-budget.xml", 2, 3, "timeBudget"},
    {"58-huge-time-budget.xml", 2, 3, "timeBudget"},
    {"59-negative-weight.xml", 2, 4, "climb"},
    {"60-huge-fps.xml", 2, 3, "fps"},
    {"61-fractional-fps.xml", 2, 3, "fps"},
    {"62-zero-width.xml", 2, 3, "width"},
    {"63-stairs-too-long.xml", 2, 5, "100 km"},
    {"64-too-many-segments.xml", 2, 104, "1000000 segments"},
    {"65-goal-behind-start.xml", 2, 6, "ahead of 'from'"},
    {"66-goal-at-start.xml", 2, 6, "ahead of 'from'"},
    {"67-start-before-terrain.xml", 2, 6, "outside the terrain"},
    {"68-input-goal-outside.xml", 2, 7, "goal"},
    {"69-input-negative-time.xml", 2, 7, "at"},
    {"70-input-zero-speed.xml", 2, 7, "speed"},
    {"71-profile-folds-back.xml", 2, 5, "decreases"},
    {"72-billion-laughs.xml", 2, 2, "DOCTYPE"},
    {"73-external-entity-passwd.xml", 2, 2, "DOCTYPE"},
    {"74-external-parameter-entity.xml", 2, 2, "DOCTYPE"},
    {"75-doctype-web-address.xml", 2, 2, "DOCTYPE"},
    {"76-doctype-after-comment.xml", 2, 4, "DOCTYPE"},
    {"77-xml-1-1.xml", 2, 4, "invalid character"},
    {"78-path-one-point.xml", 2, 8, "at least two points"},
    {"79-path-no-points.xml", 2, 8, "point"},
    {"80-path-repeated-point.xml", 2, 11, "path point 3"},
    {"81-path-nan-point.xml", 2, 10, "'x'"},
    {"82-path-infinite-point.xml", 2, 10, "'y'"},
    {"83-path-huge-point.xml", 2, 10, "path point 2"},
    {"84-path-leaves-terrain.xml", 2, 8, "leaves its terrain"},
    {"85-path-corner-on-stairs.xml", 2, 5, "terrain feature 2"},
    {"86-path-turns-back.xml", 2, 10, "path point 2"},
    {"87-path-negative-radius.xml", 2, 8, "cornerRadius"},
    {"88-path-point-missing-y.xml", 2, 10, "'y'"},
    {"89-path-point-unknown-attribute.xml", 2, 10, "'z'"},
    {"90-path-before-terrain.xml", 2, 3, "path"},
    {"91-path-route-off-path.xml", 2, 12, "off the path"},
    {"92-path-radius-does-not-fit.xml", 2, 11, "does not fit"},
    {"93-path-input-goal-off-path.xml", 2, 12, "goal"},
    {"94-path-corner-too-tight.xml", 2, 8, "corners need a radius of at least"},
    {"95-path-two-paths.xml", 2, 12, "path"},
    {"96-ramp-too-steep.xml", 2, 5, "steeper than any foot can stand on"},
    {"97-ramp-nan-rise.xml", 2, 6, "rise"},
    {"96-field-height-count.xml", 2, 5, "has 324 heights where 25 by 13 grid points need 325"},
    {"97-field-hundred-million.xml", 2, 5, "heightField attribute 'xDimension'"},
    {"98-field-nan-height.xml", 2, 5, "height 3 ('NaN') is not a finite number"},
    {"99-field-too-steep.xml", 2, 5, "heightField attribute 'heights': has a slope of"},
    {"100-field-path-leaves.xml", 2, 7, "leaves its height field"},
    {"101-field-no-path.xml", 2, 5, "needs a <path>"},
};

void PrintTo(const HostileWorld& w, std::ostream* os) { *os << w.file; }

// Checks one bad world through `walk` (onto an existing output), `plan` and `plot`.
void expect_refused(const fs::path& world, int code, int line, const std::string& mentions,
                    const fs::path& dir, double timeout = 30) {
  const fs::path existing = dir / "existing.x3d";
  write_all(existing, precious);
  const auto before = listing(dir);
  const std::string where = world.string() + ":" + (line > 0 ? std::to_string(line) + ":" : "");
  const std::vector<std::vector<std::string>> commands = {
      {"walk", world.string(), "-o", existing.string()},
      {"walk", world.string(), "-o", (dir / "new.wrl").string(), "--markers"},
      {"plan", "--json", world.string()},
      {"plot", world.string(), "-o", (dir / "new.svg").string()},
  };
  for (const auto& args : commands) {
    const Outcome run = run_stride(args, dir, timeout);
    expect_clean_failure(args, run, code);
    expect_no_leak(args, run);
    EXPECT_NE(run.err.find(where), std::string::npos)
        << "expected '" << where << "': " << describe(args, run);
    EXPECT_NE(run.err.find(mentions), std::string::npos)
        << "expected '" << mentions << "': " << describe(args, run);
    EXPECT_EQ(listing(dir), before) << "a file was left behind: " << describe(args, run);
    EXPECT_TRUE(read_all(existing) == precious) << "the existing output changed: " << describe(args, run);
  }
}

class HostileWorldFile : public ::testing::TestWithParam<HostileWorld> {};

TEST_P(HostileWorldFile, IsRefusedCleanly) {
  const HostileWorld& bad = GetParam();
  const fs::path world = hostile_dir / bad.file;
  ASSERT_TRUE(fs::is_regular_file(world)) << world;
  expect_refused(world, bad.code, bad.line, bad.mentions, fresh_dir(bad.file));
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileWorldFile, ::testing::ValuesIn(hostile_worlds),
                         [](const auto& param_info) {
                           std::string name = param_info.param.file;
                           name = "f" + name.substr(0, name.find('.'));
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(HostileWorldFile, EveryFileIsListedAndTheCorpusIsLargeEnough) {
  std::vector<std::string> on_disk, listed;
  for (const auto& entry : fs::directory_iterator(hostile_dir)) on_disk.push_back(entry.path().filename());
  for (const auto& w : hostile_worlds) listed.push_back(w.file);
  std::sort(on_disk.begin(), on_disk.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(on_disk, listed);
  EXPECT_GE(listed.size(), 60u);
}

// ---------------------------------------------------------------------------------------------------------------
// Worlds made at test time (too big to commit) and paths that are not world files.

std::string repeated(const std::string& head, const std::string& unit, std::size_t count,
                     const std::string& tail) {
  std::string text = head;
  text.reserve(head.size() + unit.size() * count + tail.size());
  for (std::size_t i = 0; i < count; ++i) text += unit;
  return text + tail;
}

TEST(GeneratedWorld, AMillionFeaturesAreRefusedNamingTheLimit) {
  // 16 000 034 bytes: just under the 16 MiB file limit, so the feature limit is what refuses it.
  const fs::path dir = fresh_dir("million");
  const fs::path world = dir.parent_path() / "million.xml";
  write_all(world, repeated("<world><terrain>", "<step rise=\"0\"/>", 1'000'000, "</terrain></world>"));
  expect_refused(world, 2, 1, "100000", dir, 120);
}

TEST(GeneratedWorld, AHeightFieldOverThePointLimitIsRefusedFromItsDimensions) {
  // 2001 by 2000 grid points with all 4 002 000 heights (8 MB): refused by the dimensions, before the
  // heights are parsed or anything the size of the grid is allocated.
  const fs::path dir = fresh_dir("field");
  const fs::path world = dir.parent_path() / "field.xml";
  write_all(world, repeated("<world><terrain>\n<heightField xDimension=\"2001\" yDimension=\"2000\" "
                            "xSpacing=\"0.1\" ySpacing=\"0.1\" heights=\"",
                            "0 ", 2001 * 2000,
                            "\"/></terrain><path><point x=\"1\" y=\"1\"/><point x=\"2\" y=\"1\"/></path>"
                            "</world>"));
  expect_refused(world, 2, 2, "2001 by 2000 grid points are more than the 4000000 allowed", dir);
}

TEST(GeneratedWorld, AFileOverTheSizeLimitIsRefusedUnread) {
  const fs::path dir = fresh_dir("huge");
  const fs::path world = dir.parent_path() / "huge.xml";
  write_all(world, repeated("<world><terrain>", "<flat length=\"1\"/>", 1'000'000, "</terrain></world>"));
  ASSERT_GT(fs::file_size(world), 16u << 20);
  expect_refused(world, 2, 0, "16777216", dir);
}

TEST(GeneratedWorld, DeepNestingIsRefused) {
  const fs::path dir = fresh_dir("deep");
  const fs::path world = dir.parent_path() / "deep.xml";
  std::string text = "<world><terrain>";
  for (int i = 0; i < 100000; ++i) text += "<flat>";
  for (int i = 0; i < 100000; ++i) text += "</flat>";
  write_all(world, text + "</terrain></world>");
  expect_refused(world, 2, 1, "depth", dir);
}

TEST(GeneratedWorld, EndlessAndEmptyDevicesAreRefused) {
  const fs::path dir = fresh_dir("devices");
  expect_refused("/dev/zero", 2, 0, "16777216", dir);  // an endless stream: the size limit stops the read
  expect_refused("/dev/urandom", 2, 0, "16777216", dir);
  expect_refused("/dev/null", 2, 1, "empty", dir);
}

TEST(GeneratedWorld, PathsThatAreNotFilesAreIoErrors) {
  const fs::path dir = fresh_dir("paths");
  const fs::path holder = dir.parent_path() / "paths-holder";
  fs::create_directories(holder / "a-directory.xml");
  fs::remove(holder / "loop.xml");
  fs::create_symlink("loop.xml", holder / "loop.xml");
  expect_refused(holder / "a-directory.xml", 1, 0, "cannot read", dir);
  expect_refused(holder / "missing.xml", 1, 0, "No such file", dir);
  expect_refused(holder / "loop.xml", 1, 0, "symbolic links", dir);
  expect_refused(holder / "a-directory.xml" / "", 1, 0, "cannot", dir);
}

TEST(GeneratedWorld, HundredThousandFeaturesAtTheLimitArePlannedInLinearTime) {
  // At the limit: read, built and planned (the route is short) well within the timeout. (`plan`, not `walk`:
  // the scene of 100000 terrain boxes is a 20 MB file whose writing is the exporter's business; it takes
  // about 3 s in the release build but minutes under ASan, see the issue 6 report.)
  const fs::path dir = fresh_dir("limit");
  const fs::path world = dir.parent_path() / "limit.xml";
  write_all(world, repeated("<world><terrain>", "<flat length=\"0.5\"/>", 100'000,
                            "</terrain><route from=\"0.3\" to=\"3\"/></world>"));
  const std::vector<std::string> args = {"plan", "--json", world.string()};
  const Outcome run = run_stride(args, dir, 60);
  EXPECT_FALSE(run.hung) << describe(args, run);
  EXPECT_EQ(run.code, 0) << describe(args, run);
  EXPECT_NE(run.out.find("\"footsteps\""), std::string::npos) << run.out.substr(0, 500);
  EXPECT_TRUE(listing(dir).empty());
}

// ---------------------------------------------------------------------------------------------------------------
// Bad command lines. Each runs in a directory holding an existing output (existing.x3d), a regular file
// (a-file) and an empty directory named like an output (a-dir.x3d); all three must be as they were after.

struct HostileCommand {
  const char* name;
  std::vector<std::string> args;  // @W: worlds/flat.xml, @D: the case's directory
  int code;
  std::string mentions;
};

const std::string long_name(300, 'n');
const std::string huge_argument(100'000, 'w');

const std::vector<HostileCommand> hostile_commands = {
    // Output paths that cannot be written (I/O: exit 1).
    {"output_parent_is_a_file", {"walk", "@W", "-o", "@D/a-file/out.x3d"}, 1, "a-file/out.x3d"},
    {"output_in_proc", {"walk", "@W", "-o", "/proc/stride-hostile.x3d"}, 1, "/proc/stride-hostile.x3d"},
    {"output_in_missing_directory", {"walk", "@W", "-o", "@D/missing/out.x3d"}, 1, "missing/out.x3d"},
    {"output_is_a_directory", {"walk", "@W", "-o", "@D/a-dir.x3d"}, 1, "a-dir.x3d"},
    {"output_name_too_long", {"walk", "@W", "-o", "@D/" + long_name + ".x3d"}, 1, long_name},
    {"plot_output_parent_is_a_file", {"plot", "@W", "-o", "@D/a-file/p.svg"}, 1, "a-file/p.svg"},
    {"stairs_output_in_missing_directory", {"stairs", "--up", "-o", "@D/missing/s.xml"}, 1, "missing/s.xml"},
    {"stairs_scene_parent_is_a_file", {"stairs", "--up", "-o", "@D/a-file/s.x3d"}, 1, "a-file/s.x3d"},
    // World paths (I/O).
    {"world_path_empty", {"walk", "", "-o", "@D/out.x3d"}, 1, "cannot open"},
    {"world_path_huge", {"plan", huge_argument}, 1, "cannot open"},
    {"world_path_is_a_directory", {"plan", "@D/a-dir.x3d"}, 1, "a-dir.x3d"},
    // Output names the CLI cannot use (usage: exit 2).
    {"output_empty", {"walk", "@W", "-o", ""}, 2, "unknown scene format"},
    {"output_unknown_extension", {"walk", "@W", "-o", "@D/out.obj"}, 2, "unknown scene format"},
    {"output_is_the_world", {"walk", "@D/existing.x3d", "-o", "@D/existing.x3d"}, 2, "existing.x3d"},
    // Numbers out of range.
    {"fps_nan", {"walk", "@W", "-o", "@D/out.x3d", "--fps", "nan"}, 2, "fps"},
    {"fps_inf", {"walk", "@W", "-o", "@D/out.x3d", "--fps", "inf"}, 2, "fps"},
    {"fps_huge", {"walk", "@W", "-o", "@D/out.x3d", "--fps", "1e308"}, 2, "fps"},
    {"fps_negative", {"walk", "@W", "-o", "@D/out.x3d", "--fps", "-30"}, 2, "fps"},
    {"fps_word", {"walk", "@W", "-o", "@D/out.x3d", "--fps", "fast"}, 2, "fps"},
    {"speed_nan", {"plan", "@W", "--speed", "nan"}, 2, "speed"},
    {"speed_negative", {"plan", "@W", "--speed", "-1"}, 2, "speed"},
    {"speed_huge", {"plan", "@W", "--speed", "1e308"}, 2, "speed"},
    {"step_length_nan", {"plan", "@W", "--step-length", "nan"}, 2, "step"},
    {"step_length_zero", {"plan", "@W", "--step-length", "0"}, 2, "step"},
    {"lookahead_zero", {"plan", "@W", "--lookahead", "0"}, 2, "lookahead"},
    {"lookahead_seven", {"plan", "@W", "--lookahead", "7"}, 2, "lookahead"},
    {"lookahead_fraction", {"plan", "@W", "--lookahead", "1.5"}, 2, "lookahead"},
    {"search_empty", {"plan", "@W", "--search", ""}, 2, "search"},
    {"x3d_version_unknown", {"walk", "@W", "-o", "@D/out.x3d", "--x3d", "4"}, 2, "x3d"},
    {"format_unknown", {"walk", "@W", "-o", "@D/out.x3d", "--format", "obj"}, 2, "format"},
    {"title_control_character", {"walk", "@W", "-o", "@D/existing.x3d", "--title", "a\x01z"}, 2, "title"},
    {"stairs_count_zero", {"stairs", "--count", "0", "-o", "@D/s.xml"}, 2, "count"},
    {"stairs_count_huge", {"stairs", "--count", "1000000000", "-o", "@D/s.xml"}, 2, "count"},
    {"stairs_rise_nan", {"stairs", "--rise", "nan", "-o", "@D/s.xml"}, 2, "rise"},
    {"stairs_tread_inf", {"stairs", "--tread", "inf", "-o", "@D/s.xml"}, 2, "tread"},
    {"stairs_width_nan", {"stairs", "--width", "nan", "-o", "@D/s.xml"}, 2, "width"},
    {"stairs_up_and_down", {"stairs", "--up", "--down", "-o", "@D/s.xml"}, 2, "down"},
    // Malformed command lines.
    {"no_subcommand", {}, 2, "subcommand"},
    {"unknown_subcommand", {"fly"}, 2, "subcommand"},  // CLI11 says "A subcommand is required"
    {"unknown_option", {"walk", "@W", "-o", "@D/out.x3d", "--teleport"}, 2, "teleport"},
    {"output_value_missing", {"walk", "@W", "-o"}, 2, "output"},
    {"world_missing", {"plan", "--json"}, 2, "world"},
    {"extra_positional", {"walk", "@W", "@W", "-o", "@D/out.x3d"}, 2, "flat.xml"},
};

void PrintTo(const HostileCommand& c, std::ostream* os) { *os << c.name; }

class HostileCommandLine : public ::testing::TestWithParam<HostileCommand> {};

TEST_P(HostileCommandLine, IsRefusedCleanly) {
  const HostileCommand& c = GetParam();
  const fs::path dir = fresh_dir(std::string("cmd-") + c.name);
  write_all(dir / "existing.x3d", precious);
  write_all(dir / "a-file", precious);
  fs::create_directory(dir / "a-dir.x3d");
  const auto before = listing(dir);
  std::vector<std::string> args;
  for (std::string a : c.args) {
    if (a == "@W") a = flat_world.string();
    if (a.rfind("@D", 0) == 0) a = dir.string() + a.substr(2);
    args.push_back(a);
  }
  const Outcome run = run_stride(args, dir, 30);
  expect_clean_failure(args, run, c.code);
  EXPECT_NE(run.err.find(c.mentions), std::string::npos)
      << "expected '" << c.mentions << "': " << describe(args, run);
  EXPECT_EQ(listing(dir), before) << "a file was left behind: " << describe(args, run);
  EXPECT_TRUE(read_all(dir / "existing.x3d") == precious) << describe(args, run);
  EXPECT_TRUE(read_all(dir / "a-file") == precious) << describe(args, run);
  EXPECT_TRUE(fs::is_directory(dir / "a-dir.x3d") && fs::is_empty(dir / "a-dir.x3d")) << describe(args, run);
  EXPECT_FALSE(fs::exists("/proc/stride-hostile.x3d"));
}

INSTANTIATE_TEST_SUITE_P(Table, HostileCommandLine, ::testing::ValuesIn(hostile_commands),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(HostileCommandLine, TheTableIsLargeEnough) { EXPECT_GE(hostile_commands.size(), 40u); }

// Removes this process's temporary directories at the end.
class CleanHostileDirectories : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(fs::temp_directory_path() / ("stride-hostile-" + std::to_string(::getpid())), ignored);
  }
};
const auto* const clean_hostile = ::testing::AddGlobalTestEnvironment(new CleanHostileDirectories);

}  // namespace
