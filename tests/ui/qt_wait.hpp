#pragma once
// Waiting in GUI tests: the event loop keeps running while a condition is polled.
#include <QTest>
#include <cmath>

template <typename Pred>
bool waitUntil(Pred pred, int timeoutMs) {
    for (int waited = 0; waited < timeoutMs; waited += 10) {
        if (pred()) return true;
        QTest::qWait(10);
    }
    return pred();
}

inline double wrap180(double d) {
    return std::remainder(d, 360.0);
}
