// Core conventions: RNG stream, canonical JSON, headers, atomic output, sha256.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/json.hpp"
#include "crackkit/rng.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("crackkit_core_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}
std::string error_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.message();
  }
  return "(no error)";
}
}  // namespace

// The reference pcg32 demo (seed 42, stream 54) prints these first six values;
// pinning them guards every seeded output in the project.
TEST(Rng, Pcg32MatchesReferenceStream) {
  Pcg32 r(42u, 54u);
  const uint32_t expect[] = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u, 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
  for (uint32_t e : expect) EXPECT_EQ(r.next(), e);
}

// below() stays in range and uniform() in [0,1) over many draws.
TEST(Rng, BoundedAndUniformStayInRange) {
  Pcg32 r(7);
  for (int i = 0; i < 10000; ++i) {
    EXPECT_LT(r.below(13), 13u);
    double u = r.uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

// Canonical bytes: sorted keys, shortest round-trip doubles, doubles keep a
// decimal point, arrays without objects inline.
TEST(Json, CanonicalBytes) {
  Json j = {{"b", 0.1}, {"a", {1, 2, 3}}, {"c", {{"z", 1.0}, {"y", "s"}}}, {"p", {{1, 2}, {3, 4}}}};
  EXPECT_EQ(dump_canonical(j),
            "{\n  \"a\": [1,2,3],\n  \"b\": 0.1,\n  \"c\": {\n    \"y\": \"s\",\n    \"z\": 1.0\n  },\n"
            "  \"p\": [[1,2],[3,4]]\n}\n");
}

// Every double survives a write/read round trip bit for bit.
TEST(Json, DoublesRoundTrip) {
  Pcg32 r(3);
  for (int i = 0; i < 1000; ++i) {
    double d = (r.uniform() - 0.5) * std::pow(10.0, static_cast<int>(r.below(40)) - 20);
    Json back = Json::parse(dump_canonical(Json{{"x", d}}));
    EXPECT_EQ(back["x"].get<double>(), d);
  }
}

TEST(Json, RefusesNonFiniteOnWrite) {
  EXPECT_THROW(dump_canonical(Json{{"x", std::nan("")}}), Error);
}

// Header checks give the exact messages users see.
TEST(Json, HeaderChecks) {
  Json ok = make_header("crackkit.grow", 1, "crackgrow");
  EXPECT_EQ(check_header(ok, "crackkit.grow", 1, "g.json"), 1);
  EXPECT_EQ(error_text([&] { check_header(ok, "crackkit.cells", 1, "g.json"); }),
            "g.json: format is \"crackkit.grow\", expected \"crackkit.cells\"");
  Json newer = make_header("crackkit.grow", 3, "crackgrow");
  EXPECT_EQ(error_text([&] { check_header(newer, "crackkit.grow", 1, "g.json"); }),
            "g.json: crackkit.grow version 3 is newer than this tool reads (1)");
  EXPECT_EQ(error_text([&] { check_header(Json::array(), "crackkit.grow", 1, "g.json"); }),
            "g.json: expected a JSON object with \"format\": \"crackkit.grow\"");
  Json nogen = {{"format", "crackkit.grow"}, {"version", 1}};
  EXPECT_EQ(error_text([&] { check_header(nogen, "crackkit.grow", 1, "g.json"); }),
            "g.json: no \"generator\" field");
}

TEST(Json, ParseErrorsNameTheFile) {
  EXPECT_EQ(error_text([] { parse_json("", "e.json"); }), "e.json: empty file (expected JSON)");
  EXPECT_NE(error_text([] { parse_json("{\"a\":", "t.json"); }).find("t.json: not valid JSON: "), std::string::npos);
}

TEST(Json, TypedFieldMessages) {
  Json j = {{"n", "x"}, {"a", {{"b", 1}}}};
  EXPECT_EQ(error_text([&] { need_number(j, "n", "f.json"); }), "f.json: n: expected a number, got a string");
  EXPECT_EQ(error_text([&] { need(j, "m", "f.json"); }), "f.json: missing field \"m\"");
  EXPECT_EQ(error_text([&] { need_int(j["a"], "c", "f.json", "a"); }), "f.json: missing field \"a.c\"");
}

// Known SHA-256 vectors (FIPS 180-4 examples), incl. a two-block message.
TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

// A successful atomic write leaves exactly the target, with the bytes.
TEST(AtomicWrite, WritesAndLeavesNoTemporary) {
  fs::path p = scratch("ok.txt");
  write_file_atomic(p.string(), "hello\n");
  EXPECT_EQ(read_file(p.string()), "hello\n");
  int n = 0;
  for (auto& e : fs::directory_iterator(p.parent_path())) n += e.path().filename().string().find(".tmp") != std::string::npos;
  EXPECT_EQ(n, 0);
}

// Writing into a missing directory fails with CannotWrite and leaves nothing.
TEST(AtomicWrite, MissingDirectoryFailsCleanly) {
  fs::path p = scratch("nodir") / "x.json";
  try {
    write_file_atomic(p.string(), "x");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::CannotWrite);
  }
  EXPECT_FALSE(fs::exists(p));
}

// An uncommitted AtomicOutput removes its temporary and never touches the
// target: an existing file survives a failed write.
TEST(AtomicWrite, FailureKeepsExistingTarget) {
  fs::path p = scratch("keep.txt");
  write_file_atomic(p.string(), "old");
  std::string tmp;
  {
    AtomicOutput out(p.string());
    tmp = out.temp_path();
    std::ofstream(tmp) << "half";
  }
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_EQ(read_file(p.string()), "old");
}

// A read-only directory gives CannotWrite, not a crash or a partial file.
TEST(AtomicWrite, ReadOnlyDirectory) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  fs::path d = scratch("ro");
  fs::create_directories(d);
  ::chmod(d.c_str(), 0555);
  EXPECT_THROW(write_file_atomic((d / "x").string(), "x"), Error);
  ::chmod(d.c_str(), 0755);
}

TEST(Files, SameFileRefused) {
  fs::path p = scratch("same.txt");
  write_file_atomic(p.string(), "x");
  EXPECT_THROW(check_not_same_file(p.string(), p.string()), Error);
  EXPECT_NO_THROW(check_not_same_file(p.string(), scratch("other.txt").string()));
}

TEST(Files, ReadMissingFileNamesIt) {
  EXPECT_EQ(error_text([] { read_file("/nonexistent/x.png"); }), "/nonexistent/x.png: cannot open: No such file or directory");
}
