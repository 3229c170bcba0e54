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

#include "arcnav/ekf/Config.h"

#include "arcnav/ekf/Errors.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            // Keys of robot_localization that mean nothing for CSV input; accepted with a warning.
            const std::set<std::string> IGNORED_KEYS = {"map_frame",
                                                        "odom_frame",
                                                        "base_link_frame",
                                                        "world_frame",
                                                        "publish_tf",
                                                        "publish_acceleration",
                                                        "sensor_timeout",
                                                        "transform_time_offset",
                                                        "transform_timeout",
                                                        "print_diagnostics",
                                                        "debug",
                                                        "debug_out_file",
                                                        "use_control",
                                                        "permit_corrected_publication",
                                                        "reset_on_time_jump",
                                                        "predict_to_current_time",
                                                        "dynamic_process_noise_covariance",
                                                        "use_sim_time",
                                                        "control_config",
                                                        "control_timeout",
                                                        "stamped_control",
                                                        "acceleration_limits",
                                                        "deceleration_limits",
                                                        "acceleration_gains",
                                                        "deceleration_gains",
                                                        "disabled_at_startup"};

            // Per-sensor keys we ignore (ROS transport / features that need pose data).
            const std::set<std::string> IGNORED_SENSOR_SUFFIXES = {"_queue_size", "_nodelay", "_differential",
                                                                   "_relative", "_pose_use_child_frame"};

            std::string describe(const YAML::Node &node)
            {
                if (!node.IsDefined() || node.IsNull())
                    return "nothing";
                if (node.IsScalar())
                    return "'" + node.Scalar() + "'";
                if (node.IsSequence())
                    return "a list of " + std::to_string(node.size());
                return "a map";
            }

            class Reader
            {
            public:
                Reader(const YAML::Node &root, std::string file) : root_(root), file_(std::move(file))
                {
                }

                bool has(const std::string &key) const
                {
                    return root_[key].IsDefined();
                }

                double number(const std::string &key, double fallback, const std::string &expected)
                {
                    used_.insert(key);
                    const YAML::Node node = root_[key];
                    if (!node.IsDefined())
                        return fallback;
                    return scalarNumber(node, key, expected);
                }

                bool boolean(const std::string &key, bool fallback)
                {
                    used_.insert(key);
                    const YAML::Node node = root_[key];
                    if (!node.IsDefined())
                        return fallback;
                    bool value = false;
                    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
                        throw ConfigError(file_, key, "true or false", describe(node));
                    return value;
                }

                std::string string(const std::string &key)
                {
                    used_.insert(key);
                    const YAML::Node node = root_[key];
                    if (!node.IsDefined())
                        return "";
                    if (!node.IsScalar())
                        throw ConfigError(file_, key, "a file name", describe(node));
                    return node.Scalar();
                }

                UpdateMask mask(const std::string &key)
                {
                    used_.insert(key);
                    const YAML::Node node = root_[key];
                    UpdateMask mask{};
                    if (!node.IsDefined())
                        return mask;
                    if (!node.IsSequence() || node.size() != STATE_SIZE)
                        throw ConfigError(file_, key,
                                          "a list of 15 booleans (x y z roll pitch yaw vx vy vz vroll "
                                          "vpitch vyaw ax ay az)",
                                          describe(node));
                    for (int i = 0; i < STATE_SIZE; ++i)
                    {
                        bool value = false;
                        if (!node[i].IsScalar() || !YAML::convert<bool>::decode(node[i], value))
                            throw ConfigError(file_, key + "[" + std::to_string(i) + "] (" + stateName(i) + ")",
                                              "true or false", describe(node[i]));
                        mask[i] = value;
                    }
                    return mask;
                }

                StateVector vector(const std::string &key, const StateVector &fallback)
                {
                    used_.insert(key);
                    const YAML::Node node = root_[key];
                    if (!node.IsDefined())
                        return fallback;
                    if (!node.IsSequence() || node.size() != STATE_SIZE)
                        throw ConfigError(file_, key, "a list of 15 numbers", describe(node));
                    StateVector v;
                    for (int i = 0; i < STATE_SIZE; ++i)
                        v(i) = scalarNumber(node[i], key + "[" + std::to_string(i) + "]", "a number");
                    return v;
                }

                /** 225 numbers (robot_localization's row-major 15x15) or 15 (the diagonal). */
                StateMatrix covariance(const std::string &key, const StateMatrix &fallback)
                {
                    used_.insert(key);
                    const YAML::Node node = root_[key];
                    if (!node.IsDefined())
                        return fallback;
                    const std::string expected = "a list of 225 numbers (row-major 15x15) or 15 (the diagonal)";
                    if (!node.IsSequence() || (node.size() != 225 && node.size() != STATE_SIZE))
                        throw ConfigError(file_, key, expected, describe(node));
                    StateMatrix m = StateMatrix::Zero();
                    const bool diagonal = node.size() == STATE_SIZE;
                    for (std::size_t k = 0; k < node.size(); ++k)
                    {
                        const double value = scalarNumber(node[k], key + "[" + std::to_string(k) + "]", "a number");
                        if (diagonal)
                            m(k, k) = value;
                        else
                            m(k / STATE_SIZE, k % STATE_SIZE) = value;
                    }
                    for (int i = 0; i < STATE_SIZE; ++i)
                    {
                        if (m(i, i) < 0.0)
                            throw ConfigError(file_,
                                              key + " diagonal entry " + std::to_string(i) + " (" + stateName(i) + ")",
                                              "a variance >= 0", std::to_string(m(i, i)));
                        for (int j = 0; j < i; ++j)
                            if (std::abs(m(i, j) - m(j, i)) > 1e-12 * (1.0 + std::abs(m(i, j))))
                                throw ConfigError(file_, key, "a symmetric matrix",
                                                  "entry (" + std::to_string(i) + "," + std::to_string(j) + ") != (" +
                                                      std::to_string(j) + "," + std::to_string(i) + ")");
                    }
                    return m;
                }

                double scalarNumber(const YAML::Node &node, const std::string &key, const std::string &expected)
                {
                    double value = 0.0;
                    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
                        throw ConfigError(file_, key, expected, describe(node));
                    return value;
                }

                const std::set<std::string> &used() const
                {
                    return used_;
                }
                const std::string &file() const
                {
                    return file_;
                }

            private:
                YAML::Node root_;
                std::string file_;
                std::set<std::string> used_;
            };

            double positive(Reader &reader, const std::string &key, double fallback)
            {
                const double value = reader.number(key, fallback, "a number > 0");
                if (!(value > 0.0))
                    throw ConfigError(reader.file(), key, "a number > 0", std::to_string(value));
                return value;
            }

            void checkMask(const Reader &reader, const SensorConfig &sensor)
            {
                for (int i = 0; i < STATE_SIZE; ++i)
                {
                    if (!sensor.mask[i])
                        continue;
                    bool ok = false;
                    std::string provides;
                    if (sensor.type == SensorType::Odometry)
                    {
                        ok = i >= VX && i <= VYAW;
                        provides = "odometry CSV files carry the twist only (vx vy vz vroll vpitch vyaw)";
                    }
                    else
                    {
                        ok = (i >= ROLL && i <= YAW) || (i >= VROLL && i <= VYAW) || i >= AX;
                        provides = "IMU CSV files carry orientation, angular velocity and linear acceleration";
                    }
                    if (!ok)
                        throw ConfigError(reader.file(),
                                          sensor.name + "_config[" + std::to_string(i) + "] (" + stateName(i) + ")",
                                          "false: " + provides, "true");
                }
            }

            std::string resolve(const std::string &file, const std::string &path)
            {
                if (path.empty() || file == "<string>")
                    return path;
                const std::filesystem::path p(path);
                if (p.is_absolute())
                    return path;
                return (std::filesystem::path(file).parent_path() / p).string();
            }

            void readSensors(Reader &reader, const std::string &prefix, SensorType type, EkfConfig &config)
            {
                for (int n = 0;; ++n)
                {
                    const std::string name = prefix + std::to_string(n);
                    if (!reader.has(name) && !reader.has(name + "_config"))
                        break;
                    SensorConfig sensor;
                    sensor.name = name;
                    sensor.type = type;
                    sensor.path = resolve(reader.file(), reader.string(name));
                    if (!reader.has(name + "_config"))
                        throw ConfigError(reader.file(), name + "_config", "a list of 15 booleans for sensor " + name,
                                          "nothing");
                    sensor.mask = reader.mask(name + "_config");
                    checkMask(reader, sensor);
                    sensor.twistRejectionThreshold =
                        positive(reader, name + "_twist_rejection_threshold", NO_REJECTION);
                    sensor.poseRejectionThreshold = positive(reader, name + "_pose_rejection_threshold", NO_REJECTION);
                    if (type == SensorType::Imu)
                    {
                        sensor.linearAccelerationRejectionThreshold =
                            positive(reader, name + "_linear_acceleration_rejection_threshold", NO_REJECTION);
                        sensor.removeGravitationalAcceleration =
                            reader.boolean(name + "_remove_gravitational_acceleration", false);
                    }
                    config.sensors.push_back(sensor);
                }
            }

            EkfConfig parseNode(YAML::Node root, const std::string &file)
            {
                if (!root.IsDefined() || root.IsNull())
                    throw ConfigError(file, "<root>", "a YAML map of robot_localization keys", "an empty document");
                if (!root.IsMap())
                    throw ConfigError(file, "<root>", "a YAML map of robot_localization keys", describe(root));
                // ROS 2 parameter files: `node_name: {ros__parameters: {...}}`.
                if (root.size() == 1 && root.begin()->second.IsMap() && root.begin()->second["ros__parameters"])
                    root = root.begin()->second["ros__parameters"];

                Reader reader(root, file);
                EkfConfig config;
                config.source = file;
                config.frequency = positive(reader, "frequency", config.frequency);
                config.gravitationalAcceleration =
                    positive(reader, "gravitational_acceleration", config.gravitationalAcceleration);
                FilterParams &f = config.filter;
                f.twoDMode = reader.boolean("two_d_mode", f.twoDMode);
                f.smoothLaggedData = reader.boolean("smooth_lagged_data", f.smoothLaggedData);
                f.historyLength = reader.number("history_length", f.historyLength, "a number of seconds >= 0");
                if (f.historyLength < 0.0)
                    throw ConfigError(file, "history_length", "a number of seconds >= 0",
                                      std::to_string(f.historyLength));
                f.initialState = reader.vector("initial_state", f.initialState);
                f.processNoiseCovariance = reader.covariance("process_noise_covariance", f.processNoiseCovariance);
                f.initialEstimateCovariance =
                    reader.covariance("initial_estimate_covariance", f.initialEstimateCovariance);

                readSensors(reader, "odom", SensorType::Odometry, config);
                readSensors(reader, "imu", SensorType::Imu, config);

                for (const auto &item : root)
                {
                    const std::string key = item.first.as<std::string>();
                    if (reader.used().count(key))
                        continue;
                    if (IGNORED_KEYS.count(key))
                    {
                        config.warnings.push_back(key + ": not used with CSV input, ignored");
                        continue;
                    }
                    bool sensorKey = false;
                    for (const std::string &suffix : IGNORED_SENSOR_SUFFIXES)
                        if (key.size() > suffix.size() &&
                            key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0)
                            sensorKey = true;
                    if (sensorKey)
                        config.warnings.push_back(key + ": not supported, ignored");
                    else
                        throw ConfigError(file, key, "a known key (see doc/stack.md, EKF config keys)", "unknown key");
                }
                return config;
            }
        } // namespace

        EkfConfig parseConfig(const std::string &yamlText, const std::string &sourceName)
        {
            YAML::Node root;
            try
            {
                root = YAML::Load(yamlText);
            }
            catch (const YAML::Exception &e)
            {
                throw ConfigError(sourceName, "<syntax>", "valid YAML",
                                  "'" + e.msg + "' at line " + std::to_string(e.mark.line + 1));
            }
            return parseNode(root, sourceName);
        }

        EkfConfig loadConfig(const std::string &path)
        {
            std::ifstream in(path);
            if (!in)
                throw ConfigError(path, "<file>", "a readable YAML file", "cannot open");
            std::stringstream buffer;
            buffer << in.rdbuf();
            return parseConfig(buffer.str(), path);
        }
    } // namespace ekf
} // namespace arcnav
