#pragma once
// The gate from its request to its documents: the looks run over the ensemble's ranks (one local
// process, or MPI's under mpirun) and judged, look after look, until one decides. The command
// (verification/cli/cmd_gate.cpp) reads the options into a GateRequest and prints the table.
#include <filesystem>
#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

#include "verification/documents/progress.hpp"
#include "verification/ensemble/ranks.hpp"
#include "verification/gate/gate_documents.hpp"
#include "verification/gate/gate_run.hpp"

namespace rocksph {

struct GateExecution {
  std::filesystem::path out;  // gate.json, gate.md, gate.junit.xml; the runs in out/runs
  std::optional<int> jobs;    // runs at a time per rank (default: default_jobs)
  nlohmann::json provenance;  // of this process
  Say say;                    // progress lines, rank 0 (empty: none)
};

// Rank 0 makes the request (`request`: the options read, so that their errors are its one line),
// reads the setup (gate_setup) and locks `out` before the first run; then, look after look, every
// rank runs its share of the look's runs and rank 0 judges the look, until gate_goes_on says stop.
// Rank 0 then writes the gate's documents and returns the record (its looks, runs done and kept,
// wall time, work folder); the other ranks get nullopt. An error on any rank under MPI ends every
// rank (Ranks::abort); locally it is thrown.
std::optional<GateRecord> run_gate(const std::function<GateRequest()>& request, const GateExecution& exec,
                                   Ranks& ranks);

}  // namespace rocksph
