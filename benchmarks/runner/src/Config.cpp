/*********************************************************************
 * Software License Agreement (BSD License)
 *
 *  Copyright (c) 2026, ARC Nav authors
 *  All rights reserved.
 *
 *  Redistribution and use in source and binary forms, with or without
 *  modification, are permitted provided that the following conditions
 *  are met:
 *
 *   * Redistributions of source code must retain the above copyright
 *     notice, this list of conditions and the following disclaimer.
 *   * Redistributions in binary form must reproduce the above
 *     copyright notice, this list of conditions and the following
 *     disclaimer in the documentation and/or other materials provided
 *     with the distribution.
 *   * Neither the name of the copyright holder nor the names of its
 *     contributors may be used to endorse or promote products derived
 *     from this software without specific prior written permission.
 *
 *  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 *  "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 *  LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 *  FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 *  COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 *  INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 *  BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES;
 *  LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
 *  CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 *  LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 *  ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 *  POSSIBILITY OF SUCH DAMAGE.
 *********************************************************************/

/* Authors: ARC Nav authors */

#include "arcnav/benchmark/Config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "arcnav/benchmark/OmplAppConfig.h"
#include "arcnav/benchmark/Planners.h"

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            std::string joined(const std::vector<std::string> &names)
            {
                std::string out;
                for (const auto &n : names)
                    out += (out.empty() ? "" : ", ") + n;
                return out;
            }

            // Reads fields of one mapping and reports errors as "label:line: path.field: expected ..., got ...".
            class Reader
            {
            public:
                Reader(const std::string &label, const YAML::Node &node, std::string path)
                    : label_(label), node_(node), path_(std::move(path))
                {
                }

                [[noreturn]] void fail(const YAML::Node &at, const std::string &field, const std::string &what) const
                {
                    std::ostringstream msg;
                    msg << label_;
                    const YAML::Mark mark = at.IsDefined() ? at.Mark() : node_.Mark();
                    if (mark.line >= 0)
                        msg << ":" << mark.line + 1;
                    msg << ": " << qualified(field) << ": " << what;
                    throw ConfigError(msg.str());
                }

                std::string qualified(const std::string &field) const
                {
                    if (path_.empty())
                        return field;
                    return field.empty() ? path_ : path_ + "." + field;
                }

                std::string where(const YAML::Node &at) const
                {
                    const YAML::Mark mark = at.Mark();
                    return mark.line >= 0 ? label_ + ":" + std::to_string(mark.line + 1) : label_;
                }

                bool has(const std::string &field) const
                {
                    return static_cast<bool>(node_[field]);
                }

                YAML::Node get(const std::string &field) const
                {
                    return node_[field];
                }

                YAML::Node require(const std::string &field, const std::string &expected) const
                {
                    YAML::Node n = node_[field];
                    if (!n)
                        fail(node_, field, "missing field; expected " + expected);
                    return n;
                }

                static std::string text(const YAML::Node &n)
                {
                    if (n.IsScalar())
                        return n.Scalar();
                    if (n.IsSequence())
                        return "a list";
                    if (n.IsMap())
                        return "a mapping";
                    return "nothing";
                }

                std::string string(const std::string &field, const std::string &expected, bool required,
                                   const std::string &fallback = "") const
                {
                    YAML::Node n = required ? require(field, expected) : get(field);
                    if (!n)
                        return fallback;
                    if (!n.IsScalar() || n.Scalar().empty())
                        fail(n, field, "expected " + expected + ", got " + text(n));
                    return n.Scalar();
                }

                double number(const std::string &field, double low, double high, bool required, double fallback,
                              bool lowOpen = false) const
                {
                    std::ostringstream expected;
                    expected << "a number in " << (lowOpen ? "(" : "[") << low << ", " << high << "]";
                    YAML::Node n = required ? require(field, expected.str()) : get(field);
                    if (!n)
                        return fallback;
                    double v = 0.0;
                    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || v < low || v > high ||
                        (lowOpen && v <= low))
                        fail(n, field, "expected " + expected.str() + ", got '" + text(n) + "'");
                    return v;
                }

                unsigned long integer(const std::string &field, unsigned long low, unsigned long high, bool required,
                                      unsigned long fallback) const
                {
                    const std::string expected =
                        "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
                    YAML::Node n = required ? require(field, expected) : get(field);
                    if (!n)
                        return fallback;
                    long long v = 0;
                    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < static_cast<long long>(low) ||
                        v > static_cast<long long>(high))
                        fail(n, field, "expected " + expected + ", got '" + text(n) + "'");
                    return static_cast<unsigned long>(v);
                }

                bool boolean(const std::string &field, bool fallback) const
                {
                    YAML::Node n = get(field);
                    if (!n)
                        return fallback;
                    bool v = false;
                    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
                        fail(n, field, "expected true or false, got '" + text(n) + "'");
                    return v;
                }

                // Rejects fields that are not in `allowed` (typos would otherwise be silently ignored).
                void onlyFields(const std::vector<std::string> &allowed, const std::string &context) const
                {
                    for (const auto &entry : node_)
                    {
                        const std::string key = entry.first.Scalar();
                        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
                            fail(entry.first, key,
                                 "unknown field " + context + "; expected one of: " + joined(allowed));
                    }
                }

            private:
                const std::string &label_;
                YAML::Node node_;
                std::string path_;
            };

            // Fields every problem may have, and the extra fields of each kind.
            const std::vector<std::string> kCommonProblemFields{"name", "kind", "time_limit"};
            const std::map<std::string, std::vector<std::string>> &kindFields()
            {
                static const std::map<std::string, std::vector<std::string>> fields{
                    {"random_boxes", {"dimension", "seed", "num_boxes", "obstacle_fraction"}},
                    {"wall_gap", {"dimension", "gap_width", "wall_thickness"}},
                    {"start_enclosure", {"dimension", "enclosure_half_size", "wall_thickness", "opening"}},
                    {"goal_enclosure", {"dimension", "enclosure_half_size", "wall_thickness", "opening"}},
                    {"double_enclosure", {"dimension", "enclosure_half_size", "wall_thickness", "opening"}},
                    {"se2_boxes", {"seed"}},
                    {"se3_boxes", {"seed"}},
                    {"dubins_boxes", {"seed", "turning_radius"}},
                    {"reeds_shepp_boxes", {"seed", "turning_radius"}},
                    {"grid_map", {"map_file"}},
                    {"octomap", {"map", "robot", "space", "height", "engine", "unknown", "margin", "start", "goal"}},
                    {"sim_world",
                     {"world", "resolution", "robot", "space", "height", "engine", "unknown", "margin", "start",
                      "goal"}},
                };
                return fields;
            }

            bool isEnclosure(const std::string &kind)
            {
                return kind == "start_enclosure" || kind == "goal_enclosure" || kind == "double_enclosure";
            }

            std::string resolvePath(const std::string &baseDir, const std::string &path)
            {
                if (path.empty() || path[0] == '/' || baseDir.empty())
                    return path;
                return baseDir + "/" + path;
            }

            // The fields of the 3D-map kinds (octomap, sim_world). The robot description is checked when the problem
            // is built (by the 3D-world layer; --check builds every problem).
            void readMap(const Reader &r, const std::string &baseDir, ProblemSpec &p)
            {
                auto &m = p.map;
                auto &o = m.options;
                auto choice =
                    [&r](const char *field, const std::vector<std::string> &values, const std::string &fallback)
                {
                    const std::string v = r.string(field, "one of: " + joined(values), false, fallback);
                    if (std::find(values.begin(), values.end(), v) == values.end())
                        r.fail(r.get(field), field, "expected one of: " + joined(values) + ", got '" + v + "'");
                    return v;
                };
                if (p.kind == "octomap")
                {
                    m.file = resolvePath(baseDir, r.string("map", "the path of an OctoMap file (.bt or .ot)", true));
                    if (!std::ifstream(m.file))
                        r.fail(r.get("map"), "map",
                               "cannot read '" + m.file +
                                   "'; expected an existing, readable .bt or .ot file (relative paths are resolved "
                                   "against the config's folder)");
                }
                else
                {
                    m.world = r.string("world", "'lab', 'corridor' or the path of a simulator world YAML file", true);
                    if (m.world != "lab" && m.world != "corridor")
                    {
                        m.world = resolvePath(baseDir, m.world);
                        if (!std::ifstream(m.world))
                            r.fail(r.get("world"), "world",
                                   "cannot read '" + m.world +
                                       "'; expected 'lab', 'corridor' or an existing world YAML file (relative paths "
                                       "are resolved against the config's folder)");
                    }
                    m.resolution = r.number("resolution", 0.01, 1.0, false, 0.05);
                }
                o.robot = r.string("robot", "a body description (point, sphere:R, box:SX,SY,SZ, mesh:FILE, ...)", true);
                if (o.robot.rfind("mesh:", 0) == 0)
                    o.robot = "mesh:" + resolvePath(baseDir, o.robot.substr(5));
                o.space = choice("space", {"r3", "se2", "se3"}, "r3");
                o.height = r.number("height", -1e6, 1e6, false, 0.0);
                o.engine = choice("engine", {"fast", "exact"}, "fast");
                o.unknown = choice("unknown", {"occupied", "free"}, "occupied");
                o.margin = r.number("margin", 0.0, 10.0, false, 0.0);
                const std::size_t count = o.space == "se3" ? 7u : 3u;
                const std::string expected = o.space == "r3"    ? "[x, y, z]"
                                             : o.space == "se2" ? "[x, y, yaw]"
                                                                : "[x, y, z, qx, qy, qz, qw]";
                for (const char *field : {"start", "goal"})
                {
                    const YAML::Node n = r.require(field, "a list " + expected + " (space " + o.space + ")");
                    std::vector<double> values;
                    double v = 0.0;
                    if (n.IsSequence())
                        for (const auto &item : n)
                            if (item.IsScalar() && YAML::convert<double>::decode(item, v) && std::isfinite(v))
                                values.push_back(v);
                    if (!n.IsSequence() || values.size() != n.size() || values.size() != count)
                        r.fail(n, field,
                               "expected a list of " + std::to_string(count) + " numbers " + expected + " for space " +
                                   o.space + ", got " + Reader::text(n));
                    (std::string(field) == "start" ? o.start : o.goal) = values;
                }
            }

            ProblemSpec readProblem(const std::string &label, const std::string &baseDir, const YAML::Node &node,
                                    std::size_t index, double defaultTime)
            {
                const std::string path = "problems[" + std::to_string(index) + "]";
                Reader r(label, node, path);
                if (!node.IsMap())
                    r.fail(node, "", "expected a mapping with at least 'name' and 'kind', got " + Reader::text(node));
                ProblemSpec p;
                p.where = r.where(node);
                p.name = r.string("name", "a problem name (letters, digits, '_', '-', '.')", true);
                if (p.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
                    std::string::npos)
                    r.fail(r.get("name"), "name",
                           "expected letters, digits, '_', '-' or '.' only, got '" + p.name + "'");
                std::vector<std::string> kinds;
                for (const auto &k : kindFields())
                    kinds.push_back(k.first);
                p.kind = r.string("kind", "one of: " + joined(kinds), true);
                const auto fields = kindFields().find(p.kind);
                if (fields == kindFields().end())
                    r.fail(r.get("kind"), "kind",
                           "unknown problem kind '" + p.kind + "'; expected one of: " + joined(kinds));
                std::vector<std::string> allowed = kCommonProblemFields;
                allowed.insert(allowed.end(), fields->second.begin(), fields->second.end());
                r.onlyFields(allowed, "for kind '" + p.kind + "'");

                p.timeLimit = r.number("time_limit", 0.0, 1e6, false, defaultTime, true);
                const auto &f = fields->second;
                auto uses = [&f](const char *field) { return std::find(f.begin(), f.end(), field) != f.end(); };
                if (uses("dimension"))
                    p.dimension = static_cast<unsigned int>(r.integer("dimension", 2, 16, true, 0));
                if (uses("seed"))
                    p.seed = static_cast<std::uint32_t>(r.integer("seed", 0, 4294967295ul, false, 1));
                p.numBoxes = static_cast<unsigned int>(r.integer("num_boxes", 0, 100000, false, 0));
                p.obstacleFraction = r.number("obstacle_fraction", 0.0, 0.9, false, 0.3);
                p.gapWidth = r.number("gap_width", 0.0, 0.5, false, 0.1, true);
                if (isEnclosure(p.kind))
                {
                    p.wallThickness = r.number("wall_thickness", 0.0, 0.1, false, 0.02, true);
                    p.enclosureHalfSize = r.number("enclosure_half_size", 0.0, 0.2, false, 0.1, true);
                    p.opening = r.number("opening", 0.0, 0.2, false, 0.05, true);
                    if (p.opening >= 2.0 * p.enclosureHalfSize)
                        r.fail(r.get("opening"), "opening",
                               "expected an opening narrower than the enclosure (2 x enclosure_half_size = " +
                                   std::to_string(2.0 * p.enclosureHalfSize) + ")");
                }
                else
                    p.wallThickness = r.number("wall_thickness", 0.0, 0.5, false, 0.05, true);
                p.turningRadius = r.number("turning_radius", 0.0, 1.0, false, 0.08, true);
                if (uses("map_file"))
                {
                    const std::string file = r.string("map_file", "the path of an ASCII map file", true);
                    p.mapFile = resolvePath(baseDir, file);
                    std::ifstream in(p.mapFile);
                    if (!in)
                        r.fail(r.get("map_file"), "map_file",
                               "cannot read '" + p.mapFile +
                                   "'; expected an existing, readable ASCII map file "
                                   "(relative paths are resolved against the config's folder)");
                }
                if (uses("robot"))
                    readMap(r, baseDir, p);
                return p;
            }
        } // namespace

        const std::vector<std::string> &problemKinds()
        {
            static const std::vector<std::string> kinds = []
            {
                std::vector<std::string> k;
                for (const auto &entry : kindFields())
                    k.push_back(entry.first);
                return k;
            }();
            return kinds;
        }

        ProblemSet parseProblemSet(const std::string &text, const std::string &label, const std::string &baseDir)
        {
            YAML::Node root;
            try
            {
                root = YAML::Load(text);
            }
            catch (const YAML::Exception &e)
            {
                throw ConfigError(label + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
            }
            Reader r(label, root, "");
            if (!root.IsMap())
                throw ConfigError(label + ": expected a YAML mapping with the fields name, planners and problems");
            r.onlyFields({"name", "time_limit", "memory_limit", "runs", "time_between_updates", "simplify", "seed",
                          "planners", "planner_parameters", "problems"},
                         "at the top level");

            ProblemSet set;
            set.file = label;
            set.name = r.string("name", "the name of the problem set", true);
            set.timeLimit = r.number("time_limit", 0.0, 1e6, false, 1.0, true);
            set.memoryLimit = r.number("memory_limit", 0.0, 1e7, false, 4096.0, true);
            set.runs = static_cast<unsigned int>(r.integer("runs", 1, 1000000, false, 50));
            set.timeBetweenUpdates = r.number("time_between_updates", 0.0, 1.0, false, 0.001, true);
            set.simplify = r.boolean("simplify", false);
            set.seed = static_cast<std::uint32_t>(r.integer("seed", 0, 4294967295ul, false, 1));

            const YAML::Node planners = r.require("planners", "a list of planner names");
            if (!planners.IsSequence() || planners.size() == 0)
                r.fail(planners, "planners",
                       "expected a non-empty list of planner names, got " + Reader::text(planners));
            std::set<std::string> seen;
            for (std::size_t i = 0; i < planners.size(); ++i)
            {
                const YAML::Node n = planners[i];
                const std::string field = "planners[" + std::to_string(i) + "]";
                if (!n.IsScalar())
                    r.fail(n, field, "expected a planner name, got " + Reader::text(n));
                const std::string name = n.Scalar();
                if (!isKnownPlanner(name))
                    r.fail(n, field, "unknown planner '" + name + "'; expected one of: " + joined(knownPlanners()));
                if (!seen.insert(name).second)
                    r.fail(n, field, "planner '" + name + "' is listed twice; expected each planner once");
                if (isAvailablePlanner(name))
                    set.planners.push_back(name);
                else
                    set.unavailablePlanners.push_back(name);
            }

            if (const YAML::Node params = r.get("planner_parameters"))
            {
                if (!params.IsMap())
                    r.fail(params, "planner_parameters",
                           "expected a mapping from planner name to a mapping of parameter values");
                for (const auto &entry : params)
                {
                    const std::string planner = entry.first.Scalar();
                    const std::string field = "planner_parameters." + planner;
                    if (!seen.count(planner))
                        r.fail(entry.first, field,
                               "planner '" + planner +
                                   "' is not in 'planners'; expected one of: " + joined(set.planners));
                    if (!entry.second.IsMap())
                        r.fail(entry.second, field, "expected a mapping of parameter name to value");
                    for (const auto &kv : entry.second)
                    {
                        if (!kv.second.IsScalar())
                            r.fail(kv.second, field + "." + kv.first.Scalar(), "expected a scalar value");
                        set.plannerParameters[planner][kv.first.Scalar()] = kv.second.Scalar();
                    }
                }
            }

            const YAML::Node problems = r.require("problems", "a list of problems");
            if (!problems.IsSequence() || problems.size() == 0)
                r.fail(problems, "problems", "expected a non-empty list of problems, got " + Reader::text(problems));
            std::set<std::string> names;
            for (std::size_t i = 0; i < problems.size(); ++i)
            {
                ProblemSpec p = readProblem(label, baseDir, problems[i], i, set.timeLimit);
                if (!names.insert(p.name).second)
                    throw ConfigError(p.where + ": problems[" + std::to_string(i) + "].name: problem name '" + p.name +
                                      "' is used twice; expected unique names");
                set.problems.push_back(std::move(p));
            }
            return set;
        }

        ProblemSet loadProblemSet(const std::string &path)
        {
            std::ifstream in(path);
            if (!in)
                throw ConfigError(path + ": cannot open the configuration file; expected a readable YAML file (or an "
                                         "OMPL.app .cfg file)");
            std::stringstream text;
            text << in.rdbuf();
            const auto slash = path.find_last_of('/');
            const std::string baseDir = slash == std::string::npos ? "." : path.substr(0, slash);
            if (isOmplAppConfigPath(path))
                return parseOmplAppConfig(text.str(), path, baseDir);
            return parseProblemSet(text.str(), path, baseDir);
        }
    } // namespace benchmark
} // namespace arcnav
