#ifndef ARCNAV_SIM_DEPTHPNG_H
#define ARCNAV_SIM_DEPTHPNG_H

#include "arcnav/sim/DepthCamera.h"

#include <string>

namespace arcnav
{
    namespace sim
    {
        /** \brief How a depth image is written as PNG. */
        enum class DepthPngFormat
        {
            Millimetres16, ///< 16-bit grey, depth in mm, 0 = no return (the RealSense convention); for tools
            Preview8       ///< 8-bit grey for people: near is bright, far dark, no return black
        };

        /** \brief Writes a depth image as PNG; \a maxRange scales the preview [m]. Throws std::runtime_error
            naming the file when it cannot be written. */
        void writeDepthPng(const std::string &path, const DepthImage &image,
                           DepthPngFormat format = DepthPngFormat::Preview8, double maxRange = 6.0);
    } // namespace sim
} // namespace arcnav

#endif
