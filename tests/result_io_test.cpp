#include "verification/documents/result_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

// A small made-up result: 4 x 3 particles, two AE events, three curve points.
RunResult synthetic() {
  RunResult r;
  r.params.numerics.steps = 40;
  r.params.heterogeneity.weibull_m = 2.5;
  Particles& p = r.final_state;
  p.nx = 4;
  p.ny = 3;
  p.resize(12);
  for (int i = 0; i < 12; ++i) {
    p.x0[i] = ((i % 4) + 0.5) * 1e-3;
    p.y0[i] = ((i / 4) + 0.5) * 1e-3;
    p.x[i] = p.x0[i] + 1e-6 * i;
    p.y[i] = p.y0[i] - 2e-6 * i;
    p.sxx[i] = -1e6 * i;
    p.syy[i] = -2.5e6 * i;
    p.sxy[i] = 0.1e6 * i;
    p.cohesion[i] = 33e6 + 1e5 * i;
  }
  p.state[5] = FailureState::shear;
  p.fail_step[5] = 30;
  p.state[7] = FailureState::tensile;
  p.fail_step[7] = 35;
  r.curve = {{0, 0.0, 0.0}, {20, 6e-5, 1.5e6}, {40, 1.2e-4, 3.1e6}};
  r.ae = {{20, 6e-5, 0, 0, 0.0}, {40, 1.2e-4, 2, 2, 1.5}};
  r.events = {{5, 30, 9e-5, FailureState::shear, 33.5e6, 0.02, 1.5e-3, 2.5e-3, 20e6},
              {7, 35, 1.05e-4, FailureState::tensile, 33.7e6, 0.01, 3.5e-3, 2.5e-3, 21e6}};
  auto& s = r.summary;
  s.peak_stress = 3.1e6;
  s.peak_strain = 1.2e-4;
  s.peak_step = 40;
  s.ae_before_peak = 2;
  s.ae_total = 2;
  s.ae_rate_max = 2;
  s.ae_rate_max_strain = 1.2e-4;
  s.failed_shear = 1;
  s.failed_tensile = 1;
  s.final_strain = 1.2e-4;
  s.fingerprint = 0x00ab12cd34ef5678ull;
  r.threads = 2;
  r.wall_seconds = 0.5;
  r.particle_steps_per_second = 960;
  return r;
}

fs::path temp_dir_result_io(const char* name) {
  fs::path d = fs::temp_directory_path() / (std::string(name) + "." + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of_result_io(const fs::path& path) {
  try {
    read_result(path);
    return "";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "result");
    return e.what();
  }
}

TEST(ResultIo, EverySummaryKey) {
  const auto j = result_to_json(synthetic(), nlohmann::json{{"version", "test"}});
  EXPECT_EQ(j.at("schema"), "rocksph.result/1");
  const auto& s = j.at("summary");
  for (const char* k : {"peak_stress_MPa", "peak_strain", "peak_step", "ae_before_peak", "ae_total", "ae_rate_max",
                        "ae_rate_max_strain", "failed_shear", "failed_tensile", "mode_changes", "capped_events",
                        "capped_particles", "final_strain", "fingerprint", "ae_energy_J_per_m", "drop_energy_J_per_m",
                        "wall_work_J_per_m", "energy_residual", "ae_clusters", "b_value", "b_value_sigma", "b_pre_peak",
                        "b_pre_peak_sigma"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s.size(), 23u);
  EXPECT_TRUE(s.at("b_value").is_null()) << "too few events: no number";
  EXPECT_EQ(s.at("fingerprint"), "00ab12cd34ef5678");
  EXPECT_TRUE(std::regex_match(s.at("fingerprint").get<std::string>(), std::regex("[0-9a-f]{16}")));
  EXPECT_DOUBLE_EQ(s.at("peak_stress_MPa").get<double>(), 3.1);
  for (const char* k : {"schema", "parameters", "provenance", "summary", "performance", "curve", "ae", "events",
                        "cohesion_MPa", "lattice", "final_state"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j.at("performance").at("threads"), 2);
  EXPECT_EQ(j.at("curve").at("step").size(), 3u);
  EXPECT_EQ(j.at("ae").at("bin_steps"), 20);
  EXPECT_EQ(j.at("events").size(), 2u);
  EXPECT_EQ(j.at("events")[0].at("mode"), "shear");
  EXPECT_EQ(j.at("events")[1].at("mode"), "tensile");
  EXPECT_EQ(j.at("cohesion_MPa").size(), 12u);
  EXPECT_EQ(j.at("lattice").at("nx"), 4);
  EXPECT_EQ(j.at("final_state").at("state")[5], 2);
  EXPECT_EQ(j.at("final_state").at("state")[7], 1);
  EXPECT_EQ(j.at("final_state").at("fail_step")[0], -1);
  EXPECT_NEAR(j.at("final_state").at("uy_mm")[3].get<double>(), -6e-3, 1e-15);
  // The parameters block is itself a valid config and gives back the same parameters.
  EXPECT_TRUE(params_equal(params_from_json(j.at("parameters")), synthetic().params));
}

TEST(ResultIo, WriteAndReadBack) {
  const fs::path d = temp_dir_result_io("rocksph_result_io");
  const RunResult r = synthetic();
  write_result(d, r, nlohmann::json{{"version", "test"}});
  const auto j = read_result(d / "result.json");
  EXPECT_EQ(j, result_to_json(r, nlohmann::json{{"version", "test"}}));  // every double round-trips
  EXPECT_EQ(read_file(d / "curve.csv"), "step,strain,stress_MPa\n0,0,0\n20,6e-05,1.5\n40,0.00012,3.1\n");
  EXPECT_EQ(read_file(d / "ae.csv"),
            "step_end,strain,events,cumulative,energy_J_per_m\n20,6e-05,0,0,0\n40,0.00012,2,2,1.5\n");
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  fs::remove_all(d);
}

TEST(ResultIo, ReadRejectsBadFiles) {
  const fs::path d = temp_dir_result_io("rocksph_result_bad");
  const auto good = result_to_json(synthetic(), nlohmann::json::object());
  EXPECT_NE(error_of_result_io(d / "absent.json").find("cannot read"), std::string::npos);

  write_file_atomic(d / "malformed.json", "{\"schema\": ");
  EXPECT_NE(error_of_result_io(d / "malformed.json").find("malformed JSON at byte"), std::string::npos);

  auto wrong = good;
  wrong["schema"] = "rocksph.result/0";
  write_file_atomic(d / "wrong.json", wrong.dump());
  EXPECT_NE(error_of_result_io(d / "wrong.json").find("schema: expected \"rocksph.result/1\", got \"rocksph.result/0\""), std::string::npos);

  auto noschema = good;
  noschema.erase("schema");
  write_file_atomic(d / "noschema.json", noschema.dump());
  EXPECT_NE(error_of_result_io(d / "noschema.json").find("schema: missing"), std::string::npos);

  auto nokey = good;
  nokey["summary"].erase("ae_total");
  write_file_atomic(d / "nokey.json", nokey.dump());
  EXPECT_NE(error_of_result_io(d / "nokey.json").find("summary.ae_total: missing"), std::string::npos)
      << error_of_result_io(d / "nokey.json");

  auto nofs = good;
  nofs.erase("final_state");
  write_file_atomic(d / "nofs.json", nofs.dump());
  EXPECT_NE(error_of_result_io(d / "nofs.json").find("final_state: missing"), std::string::npos);

  auto short_col = good;
  short_col["final_state"]["sxx_MPa"].erase(0);
  write_file_atomic(d / "short.json", short_col.dump());
  EXPECT_NE(error_of_result_io(d / "short.json").find("final_state.sxx_MPa: has 11 entries, expected 12"), std::string::npos)
      << error_of_result_io(d / "short.json");

  auto badparams = good;
  badparams["parameters"]["geometry"]["dx"] = -1;
  write_file_atomic(d / "params.json", badparams.dump());
  EXPECT_NE(error_of_result_io(d / "params.json").find("parameters.geometry.dx"), std::string::npos);

  // The energy and catalogue fields: optional (results written before them read), numbers where present,
  // a b-value a number or null.
  auto energy = good;
  energy["summary"]["ae_energy_J_per_m"] = "lots";
  write_file_atomic(d / "energy.json", energy.dump());
  EXPECT_NE(error_of_result_io(d / "energy.json").find("summary.ae_energy_J_per_m: must be a number"), std::string::npos)
      << error_of_result_io(d / "energy.json");
  auto b = good;
  b["summary"]["b_value"] = "1.2";
  write_file_atomic(d / "b.json", b.dump());
  EXPECT_NE(error_of_result_io(d / "b.json").find("summary.b_value: must be a number"), std::string::npos) << error_of_result_io(d / "b.json");
  auto before = good;
  for (const char* k : {"ae_energy_J_per_m", "drop_energy_J_per_m", "wall_work_J_per_m", "energy_residual", "ae_clusters",
                        "b_value", "b_value_sigma", "b_pre_peak", "b_pre_peak_sigma"})
    before["summary"].erase(k);
  write_file_atomic(d / "before.json", before.dump());
  EXPECT_EQ(error_of_result_io(d / "before.json"), "") << "a result written before the energy fields";

  write_file_atomic(d / "good.json", result_json_text(good));
  EXPECT_EQ(error_of_result_io(d / "good.json"), "");
  fs::remove_all(d);
}

TEST(ResultIo, VtkSnapshot) {
  const RunResult r = synthetic();
  const std::string v = vtk_snapshot(r.final_state, 40);
  EXPECT_EQ(v.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  EXPECT_NE(v.find("DATASET POLYDATA\nPOINTS 12 double\n"), std::string::npos);
  EXPECT_NE(v.find("VERTICES 12 24\n"), std::string::npos);
  EXPECT_NE(v.find("POINT_DATA 12\n"), std::string::npos);
  for (const char* s : {"VECTORS displacement double", "SCALARS sxx double 1", "SCALARS syy double 1",
                        "SCALARS sxy double 1", "SCALARS cohesion double 1", "SCALARS state int 1"})
    EXPECT_NE(v.find(s), std::string::npos) << s;
  // Count the point lines: 12 lines of "x y 0" between POINTS and VERTICES.
  std::istringstream in(v.substr(v.find("POINTS"), v.find("VERTICES") - v.find("POINTS")));
  std::string line;
  std::getline(in, line);
  int points = 0;
  while (std::getline(in, line)) {
    double x, y, z;
    std::istringstream ls(line);
    ASSERT_TRUE(ls >> x >> y >> z) << line;
    EXPECT_EQ(z, 0.0);
    ++points;
  }
  EXPECT_EQ(points, 12);
  // The state of particle 5 is 2 (shear).
  std::istringstream st(v.substr(v.find("SCALARS state int 1")));
  std::getline(st, line);
  std::getline(st, line);
  int s = -1;
  for (int i = 0; i <= 5; ++i) st >> s;
  EXPECT_EQ(s, 2);
}

TEST(ResultIo, InconsistentFinalStateIsRefused) {
  RunResult r = synthetic();
  r.final_state.nx = 5;
  EXPECT_THROW(result_to_json(r, nlohmann::json::object()), std::runtime_error);
}

TEST(ResultIo, LatticeSizesAreRangeChecked) {
  const fs::path d = temp_dir_result_io("rocksph_result_lattice");
  const auto good = result_to_json(synthetic(), nlohmann::json::object());
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"nx", 4611686018427387904ull}, {"ny", -3}, {"nx", 0}, {"ny", 2147483648ull}}) {
    auto bad = good;
    bad["lattice"][key] = value;
    write_file_atomic(d / "bad.json", bad.dump());
    const std::string e = error_of_result_io(d / "bad.json");
    EXPECT_NE(e.find("lattice." + key + ": must lie in [1, 2147483647]"), std::string::npos) << key << " " << e;
  }
  // Both in range, the product beyond the particle limit: refused before it sizes anything.
  auto big = good;
  big["lattice"]["nx"] = 2147483647;
  big["lattice"]["ny"] = 2;
  write_file_atomic(d / "big.json", big.dump());
  EXPECT_NE(error_of_result_io(d / "big.json").find("exceeds 2147483647 particles"), std::string::npos) << error_of_result_io(d / "big.json");
  fs::remove_all(d);
}

}  // namespace
}  // namespace rocksph
