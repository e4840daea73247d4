// plan_proof.hpp - `vsh plan-cost --prove`: on MIPS I dynamic instruction counts, nothing is paid for an effect not used.
//
// From the cost table's scenes it takes the one-light diffuse scene D1 (family diffuse1), the
// one-light diffuse + specular scene S1, and, when there is one, a diffuse scene D3 of three or
// more lights, and traces under qemu, over D1's sample:
//   (a) the plain table kernel of D1's layout (vsh_kernel_quarter, say), called directly;
//   (b) D1's plan:                         kernel instructions must equal (a)'s exactly;
//   (c) D1 with its light 2, 3, 4 times:   3 - 2 lights must equal 4 - 3 lights exactly, the
//                                          stated constant of a light (1 -> 2 is stated apart:
//                                          one light is the plain kernel, two the lane kernel);
//   (d) S1, and S1 with specular off:      the latter must equal (b) exactly;
//   (e) D3 without its third light, and D3's third light twice and three times: the third
//       light's increment in D3 must equal its own increment, so a light's cost depends on that
//       light alone (its direction sets the quarter layout's fold branches).
// Every run's output checksum must equal the host's.  Instructions are those of the kernel
// objects; the dispatch (vsh_plan_shade, vsh_shade) is a constant per call, counted apart.
#pragma once

#include <deque>
#include <filesystem>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "plan/plan_cost.hpp"

namespace vsh {

class PlanProof {
public:
    // Picks D1, S1 (and D3) from costs, throwing Error when D1 or S1 is missing; writes the
    // variants' jobs into work_dir and plans their runs on target.
    PlanProof(const std::deque<SceneCost> &costs, const LayoutTables &tables, Target &target,
              const std::filesystem::path &work_dir);

    // After Target::run().
    void finish(const std::set<std::string> &dispatch);

    // The proof's checks in order: (description, failure or empty).
    std::vector<std::pair<std::string, std::string>> checks() const;
    void print_runs(std::ostream &out) const;
    nlohmann::ordered_json json() const;

private:
    struct Run {
        std::string key;                 // "a", "b", "c2", ...
        std::string what;                // for the report
        uint32_t family = 0;             // 0: the plain kernel
        const SceneCost *cost = nullptr; // a cost-table scene's own run, not run again
        TargetRun run;
        PlanTrace trace;
    };
    void add(const std::string &key, const std::string &what, const SceneFile &scene, const std::vector<uint32_t> &sample,
             const LayoutTables &tables, Target &target, const std::filesystem::path &dir, bool plain);
    void add_cost(const std::string &key, const std::string &what, const SceneCost &cost);
    const Run *find(const std::string &key) const;
    int64_t kernel(const std::string &key) const; // -1 when the run failed

    std::deque<Run> runs_;      // stable addresses: the target holds pointers to run
    const SceneCost *d1_ = nullptr, *s1_ = nullptr, *d3_ = nullptr;
    std::string layout_;
    size_t voxels_ = 0;
    bool same_voxels_ = false;  // S1 shades D1's sample with D1's light
};

} // namespace vsh
