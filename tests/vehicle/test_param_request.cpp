// The verified PARAM_SET primitive: the echo tolerance for float32 values, stale answers,
// retries and the give-up.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/param_table.hpp"
#include "vehicle/param_request.hpp"

using namespace imu::vehicle;

TEST(ParamRequest, EchoToleranceIsRelativeToTheFloat32Value) {
    EXPECT_TRUE(paramValueMatches(1.25f, 1.25f));
    EXPECT_TRUE(paramValueMatches(0.0f, 0.0f));
    EXPECT_TRUE(paramValueMatches(0.0f, -0.0f));
    // A few ulps: a value kept as double or in other units and sent back.
    EXPECT_TRUE(paramValueMatches(0.1f, std::nextafter(0.1f, 1.0f)));
    EXPECT_TRUE(paramValueMatches(-200.0f, std::nextafter(-200.0f, 0.0f)));
    EXPECT_TRUE(paramValueMatches(2e-5f, float(double(2e-5f) * (1 + 1e-7))));
    // Small parameters are compared by their own size: EKF_BIAS_RW's default 2e-5 is not 2.9e-5,
    // which a tolerance of 1e-6 * max(1, |want|) would have accepted.
    const float biasRw = imu::fw::app::paramDef(imu::fw::app::Param::EkfBiasRw).defaultValue;
    EXPECT_FALSE(paramValueMatches(biasRw, 2.9e-5f));
    EXPECT_FALSE(paramValueMatches(0.0f, 1e-30f));
    EXPECT_FALSE(paramValueMatches(1.0f, 1.0001f));
    EXPECT_FALSE(paramValueMatches(1.0f, std::numeric_limits<float>::quiet_NaN()));
    EXPECT_FALSE(paramValueMatches(std::numeric_limits<float>::infinity(),
                                   std::numeric_limits<float>::infinity()));
}

TEST(ParamRequest, VerifiedByTheEchoNotByAnEarlierAnswer) {
    ParamRequest r({0.5, 3});
    EXPECT_EQ(r.onValue(1.5f, 0.0), ParamRequest::Answer::Ignored);  // nothing asked yet
    r.start(1.5f, 10.0);
    EXPECT_EQ(r.sends(), 1);
    EXPECT_EQ(r.onValue(1.5f, 9.9), ParamRequest::Answer::Ignored);  // from before the send
    EXPECT_FALSE(r.answered());
    EXPECT_EQ(r.onValue(1.0f, 10.1), ParamRequest::Answer::Differs);  // an older broadcast
    EXPECT_EQ(r.mismatches(), 1);
    ASSERT_TRUE(r.mismatch());
    EXPECT_EQ(*r.mismatch(), 1.0f);
    EXPECT_EQ(r.onValue(1.5f, 10.2), ParamRequest::Answer::Matches);
    r.close();
    EXPECT_EQ(r.poll(100.0), ParamRequest::Step::Wait);  // closed: nothing more to send
    EXPECT_EQ(r.onValue(1.5f, 10.3), ParamRequest::Answer::Ignored);
}

TEST(ParamRequest, ResendsOnTimeoutAndGivesUpAfterTheLimit) {
    ParamRequest r({0.5, 3});
    r.start(2.0f, 0.0);
    EXPECT_EQ(r.poll(0.5), ParamRequest::Step::Wait);  // not yet past the timeout
    EXPECT_EQ(r.poll(0.6), ParamRequest::Step::Send);
    EXPECT_EQ(r.sends(), 2);
    EXPECT_EQ(r.poll(1.0), ParamRequest::Step::Wait);  // the timeout runs from the last send
    EXPECT_EQ(r.poll(1.2), ParamRequest::Step::Send);
    EXPECT_EQ(r.sends(), 3);
    EXPECT_EQ(r.poll(1.8), ParamRequest::Step::GiveUp);
    EXPECT_EQ(r.sends(), 3);
    EXPECT_FALSE(r.answered());
    // A new start forgets the old attempt.
    r.start(3.0f, 5.0);
    EXPECT_EQ(r.sends(), 1);
    EXPECT_EQ(r.mismatches(), 0);
    EXPECT_EQ(r.value(), 3.0f);
}
