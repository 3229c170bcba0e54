#ifndef ARCNAV_EKF_OFFLINEFUSION_H
#define ARCNAV_EKF_OFFLINEFUSION_H

#include "arcnav/ekf/Config.h"
#include "arcnav/ekf/Estimator.h"
#include "arcnav/ekf/SensorCsv.h"

#include <vector>

namespace arcnav
{
    namespace ekf
    {
        /** \brief The recorded messages of one configured sensor. */
        struct SensorRecording
        {
            SensorConfig sensor;                 ///< its config
            std::vector<OdometryTwist> odometry; ///< used when sensor.type == Odometry
            std::vector<ImuSample> imu;          ///< used when sensor.type == Imu
        };

        /** \brief Result of a run over recorded data. */
        struct FusionResult
        {
            std::vector<TumPose> poses;     ///< the estimate at `frequency` Hz
            EstimatorStatistics statistics; ///< what the estimator did
        };

        /** \brief Feeds all recordings, merged by time stamp, through an Estimator and samples the estimate at
            config.frequency from the first measurement to the last. */
        FusionResult fuseRecordings(const EkfConfig &config, const std::vector<SensorRecording> &recordings);

        /** \brief Reads each sensor's CSV file (SensorConfig::path) and fuses them. Throws ConfigError when a sensor
            has no path, CsvError on bad files. */
        FusionResult fuseFiles(const EkfConfig &config);
    } // namespace ekf
} // namespace arcnav

#endif
