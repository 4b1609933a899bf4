// The parameter client against a fake vehicle on a link that drops frames both ways.
#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <random>

#include "vehicle/parameter_client.hpp"

using namespace imu::vehicle;

namespace {

class LossyFakeVehicle : public ParameterTransport {
  public:
    LossyFakeVehicle(int count, double lossUp, double lossDown, unsigned seed)
        : lossUp_(lossUp), lossDown_(lossDown), rng_(seed) {
        for (int i = 0; i < count; ++i) {
            char name[17];
            std::snprintf(name, sizeof name, "P%02d", i);
            table_.push_back({name, float(i) * 0.5f, 9, uint16_t(count), uint16_t(i)});
        }
    }
    void sendRequestList() override {
        ++lists;
        if (drop(lossUp_)) return;
        for (const auto& p : table_) queue(p);
    }
    void sendRequestRead(uint16_t index) override {
        ++reads;
        if (drop(lossUp_) || index >= table_.size()) return;
        queue(table_[index]);
    }
    void sendSet(const std::string& name, float value, uint8_t) override {
        ++sets;
        if (drop(lossUp_)) return;
        for (auto& p : table_)
            if (p.name == name) {
                if (!readOnly.count(name)) p.value = clampTo ? std::min(value, *clampTo) : value;
                queue(p);
            }
    }
    // Delivers what is in flight to the client (never from inside a transport call).
    void deliver(ParameterClient& client, double now) {
        std::deque<ParamValueInput> batch;
        batch.swap(inFlight_);
        for (const auto& p : batch) client.onParamValue(p, now);
    }
    std::vector<ParamValueInput> table_;
    std::map<std::string, bool> readOnly;
    std::optional<float> clampTo;
    int lists = 0, reads = 0, sets = 0;
    bool silent = false;

  private:
    bool drop(double p) { return silent || std::uniform_real_distribution<>(0, 1)(rng_) < p; }
    void queue(const ParamValueInput& p) {
        if (!drop(lossDown_)) inFlight_.push_back(p);
    }
    double lossUp_, lossDown_;
    std::mt19937 rng_;
    std::deque<ParamValueInput> inFlight_;
};

// Runs the client at 50 Hz of simulated time until it settles or maxS passes.
double runUntilSettled(ParameterClient& c, LossyFakeVehicle& v, double maxS) {
    double t = 0;
    for (; t < maxS; t += 0.02) {
        v.deliver(c, t);
        c.tick(t);
        const auto s = c.progress().state;
        if (s == FetchState::Complete || s == FetchState::Failed) break;
    }
    return t;
}

}  // namespace

TEST(ParameterClient, FetchesEverythingOnACleanLink) {
    LossyFakeVehicle v(40, 0, 0, 1);
    ParameterClient c(v);
    c.fetchAll(0);
    runUntilSettled(c, v, 30);
    EXPECT_EQ(c.progress().state, FetchState::Complete);
    EXPECT_EQ(c.values().size(), 40u);
    EXPECT_EQ(v.reads, 0);
}

class ParameterClientLoss : public ::testing::TestWithParam<double> {};

TEST_P(ParameterClientLoss, FetchesEverythingDespiteLoss) {
    const double loss = GetParam();
    for (unsigned seed = 1; seed <= 20; ++seed) {
        LossyFakeVehicle v(60, loss, loss, seed);
        ParameterClientSettings s;
        s.maxReadRetries = 30;
        s.maxListRetries = 10;
        ParameterClient c(v, s);
        c.fetchAll(0);
        const double took = runUntilSettled(c, v, 120);
        ASSERT_EQ(c.progress().state, FetchState::Complete)
            << "loss " << loss << " seed " << seed << ": " << c.progress().message;
        EXPECT_EQ(c.values().size(), 60u);
        if (seed == 1)
            std::printf(
                "loss %.0f%% each way: 60 parameters in %.2f s simulated, %d lists, %d "
                "reads\n",
                loss * 100, took, v.lists, v.reads);
    }
}

INSTANTIATE_TEST_SUITE_P(Loss, ParameterClientLoss, ::testing::Values(0.1, 0.3, 0.5));

TEST(ParameterClient, GivesUpWithAReasonWhenNobodyAnswers) {
    LossyFakeVehicle v(10, 0, 0, 1);
    v.silent = true;
    ParameterClient c(v);
    c.fetchAll(0);
    const double took = runUntilSettled(c, v, 60);
    EXPECT_EQ(c.progress().state, FetchState::Failed);
    EXPECT_NE(c.progress().message.find("PARAM_REQUEST_LIST"), std::string::npos);
    EXPECT_LT(took, 10.0);
}

TEST(ParameterClient, GivesUpOnAnIndexThatNeverComes) {
    LossyFakeVehicle v(10, 0, 0, 1);
    v.table_.erase(v.table_.begin() + 4);  // announces 10 but index 4 does not exist
    ParameterClient c(v);
    c.fetchAll(0);
    runUntilSettled(c, v, 60);
    EXPECT_EQ(c.progress().state, FetchState::Failed);
    EXPECT_NE(c.progress().message.find("index 4"), std::string::npos) << c.progress().message;
    EXPECT_EQ(c.missingIndices(), std::vector<uint16_t>{4});
}

TEST(ParameterClient, SetIsVerifiedByTheEchoDespiteLoss) {
    LossyFakeVehicle v(10, 0.4, 0.4, 7);
    ParameterClientSettings s;
    s.maxSetRetries = 20;
    ParameterClient c(v, s);
    c.setParameter("P03", 1.2345f, 9, 0);
    std::vector<SetOutcome> out;
    for (double t = 0; t < 30 && out.empty(); t += 0.02) {
        v.deliver(c, t);
        c.tick(t);
        out = c.takeSetOutcomes();
    }
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out[0].ok) << out[0].message;
    EXPECT_FLOAT_EQ(out[0].echoed, 1.2345f);
    std::printf("PARAM_SET at 40%% loss verified after %d attempts\n", out[0].attempts);
}

TEST(ParameterClient, SetFailsWithTheValueTheVehicleKeeps) {
    LossyFakeVehicle v(10, 0, 0, 1);
    v.clampTo = 2.0f;
    ParameterClient c(v);
    c.setParameter("P03", 5.0f, 9, 0);
    std::vector<SetOutcome> out;
    for (double t = 0; t < 30 && out.empty(); t += 0.02) {
        v.deliver(c, t);
        c.tick(t);
        out = c.takeSetOutcomes();
    }
    ASSERT_EQ(out.size(), 1u);
    EXPECT_FALSE(out[0].ok);
    EXPECT_FLOAT_EQ(out[0].echoed, 2.0f);
    EXPECT_NE(out[0].message.find("instead of"), std::string::npos) << out[0].message;
}
