// Entry point of the 2BIT* test executables: keeps OMPL's console quiet (warnings and errors only) so that a
// failing test's own output stands out; tests that check log messages capture them with LogCapture.
#include <gtest/gtest.h>

#include <ompl/util/Console.h>

int main(int argc, char **argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return RUN_ALL_TESTS();
}
