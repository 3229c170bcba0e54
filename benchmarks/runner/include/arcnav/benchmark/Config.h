// Problem-set configuration of the benchmark runner: a YAML file that names the problems, the planners and
// the benchmark request (time limit, memory limit, run count, progress sampling).
#ifndef ARCNAV_BENCHMARK_CONFIG_H
#define ARCNAV_BENCHMARK_CONFIG_H

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace arcnav
{
    namespace benchmark
    {
        /** \brief A malformed configuration. The message names the file (and line when known), the field and what
            was expected, e.g. "sets/a.yaml:12: problems[1].dimension: expected an integer in [2, 16], got '40'". */
        class ConfigError : public std::runtime_error
        {
        public:
            explicit ConfigError(const std::string &message) : std::runtime_error(message) {}
        };

        /** \brief One problem of a set. Which of the optional fields matter depends on `kind`. */
        struct ProblemSpec
        {
            /** \brief Unique name within the set; becomes the experiment name in the log and the database. */
            std::string name;
            /** \brief random_boxes, wall_gap, start_enclosure, goal_enclosure, double_enclosure, se2_boxes,
                se3_boxes, dubins_boxes, reeds_shepp_boxes or grid_map. */
            std::string kind;
            /** \brief Where the entry was read ("file:line"), for messages raised after parsing. */
            std::string where;
            unsigned int dimension{0u};
            std::uint32_t seed{1u};
            unsigned int numBoxes{0u};
            double obstacleFraction{0.3};
            double gapWidth{0.1};
            double wallThickness{0.05};
            double enclosureHalfSize{0.1};
            double opening{0.05};
            double turningRadius{0.08};
            /** \brief grid_map: the ASCII map file, resolved against the configuration file's folder. */
            std::string mapFile;
            /** \brief Seconds per run (the set's time_limit unless the problem overrides it). */
            double timeLimit{1.0};
        };

        /** \brief A whole configuration file. */
        struct ProblemSet
        {
            /** \brief The file it was read from (as given). */
            std::string file;
            /** \brief The set's name (field `name`). */
            std::string name;
            double timeLimit{1.0};
            double memoryLimit{4096.0};
            unsigned int runs{50u};
            double timeBetweenUpdates{0.001};
            bool simplify{false};
            std::uint32_t seed{1u};
            /** \brief Planner names in the order of the file, after dropping those this build lacks. */
            std::vector<std::string> planners;
            /** \brief Planners of the file that this build's OMPL does not have (skipped, with a warning). */
            std::vector<std::string> unavailablePlanners;
            /** \brief Planner name -> parameter name -> value, applied with Planner::params().setParam(). */
            std::map<std::string, std::map<std::string, std::string>> plannerParameters;
            std::vector<ProblemSpec> problems;
        };

        /** \brief Reads and validates a configuration file. Throws ConfigError. */
        ProblemSet loadProblemSet(const std::string &path);

        /** \brief Parses configuration text; `label` names it in messages and `baseDir` resolves relative paths. */
        ProblemSet parseProblemSet(const std::string &text, const std::string &label, const std::string &baseDir);

        /** \brief The problem kinds the runner knows. */
        const std::vector<std::string> &problemKinds();
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_CONFIG_H
