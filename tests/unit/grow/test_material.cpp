// Materials: the bundled files equal the compiled-in ones; bad files are refused
// with the field named.
#include "crackkit/files.hpp"
#include "grow_test_util.hpp"

using namespace growtest;

// data/materials/NAME.json holds exactly the built-in NAME (so the tools,
// which carry the built-ins, and the documented files never drift apart).
TEST(CrackMaterial, BundledFilesEqualBuiltins) {
  auto names = builtin_material_names();
  for (const char* need : {"glass", "ceramic", "stone", "wood"})
    EXPECT_NE(std::find(names.begin(), names.end(), need), names.end()) << need;
  for (const std::string& n : names) {
    std::string file = data("materials/" + n + ".json");
    ASSERT_TRUE(fs::exists(file)) << file;
    Json disk = parse_json(read_file(file), file);
    Json built = material_to_json(load_material(n));
    disk.erase("generator");
    built.erase("generator");
    EXPECT_EQ(disk, built) << n;
    // Loading by path gives the same material as loading by name.
    EXPECT_EQ(material_to_json(load_material(file)), material_to_json(load_material(n)));
  }
}

// Round trip: to_json then from_json keeps every field.
TEST(CrackMaterial, RoundTrip) {
  CrackMaterial m = load_material("wood");
  m.cost = 3.25;
  m.grain_angle = 30;
  CrackMaterial back = material_from_json(material_to_json(m), "m.json");
  EXPECT_EQ(material_to_json(back), material_to_json(m));
}

// Unknown fields, missing fields, out-of-range values, wrong format or a newer
// version: exit 1 with the file and field named.
TEST(CrackMaterial, RefusesBadFiles) {
  Json good = material_to_json(load_material("glass"));
  auto err = [&](const std::function<void(Json&)>& edit) {
    Json j = good;
    edit(j);
    return error_of([&] { material_from_json(j, "m.json"); });
  };
  EXPECT_EQ(err([](Json& j) { j["colour"] = 1; }), std::make_pair(std::string("m.json: unknown field \"colour\""), 1));
  EXPECT_EQ(err([](Json& j) { j.erase("cost"); }), std::make_pair(std::string("m.json: missing field \"cost\""), 1));
  EXPECT_EQ(err([](Json& j) { j["floor"] = 1.5; }),
            std::make_pair(std::string("m.json: floor: 1.5 is outside [0.0, 1.0]"), 1));
  EXPECT_EQ(err([](Json& j) { j["cost"] = 0; }), std::make_pair(std::string("m.json: cost: 0.0 is outside (0.0, 1000.0]"), 1));
  EXPECT_EQ(err([](Json& j) { j["branch_depth"] = 40; }),
            std::make_pair(std::string("m.json: branch_depth: 40 is outside [0, 16]"), 1));
  EXPECT_EQ(err([](Json& j) { j["format"] = "crackkit.grow"; }),
            std::make_pair(std::string("m.json: not a crackkit.material file (format is \"crackkit.grow\")"), 1));
  EXPECT_EQ(err([](Json& j) { j["version"] = 2; }),
            std::make_pair(std::string("m.json: crackkit.material version 2 is newer than 1"), 1));
  EXPECT_EQ(err([](Json& j) { j["meander"] = "lots"; }).second, 1);
  // A generator is optional (the files are written by hand).
  EXPECT_EQ(err([](Json& j) { j.erase("generator"); }).second, 0);
}

// Unknown names are usage errors listing what is built in; files are read.
TEST(CrackMaterial, NamesAndFiles) {
  auto e = error_of([] { load_material("jelly"); });
  EXPECT_EQ(e.second, 2);
  fs::path p = scratch("custom.json");
  Json j = material_to_json(load_material("stone"));
  j["name"] = "granite";
  j["cost"] = 5.0;
  write_file_atomic(p.string(), dump_canonical(j));
  CrackMaterial m = load_material(p.string());
  EXPECT_EQ(m.name, "granite");
  EXPECT_EQ(m.cost, 5.0);
  e = error_of([&] { load_material(scratch("missing.json").string()); });
  EXPECT_EQ(e.second, 1);
}
