#pragma once
#include <QTest>
#include <cmath>

template <typename Pred>
bool waitUntil(Pred pred, int timeoutMs) {
    for (int waited = 0; waited < timeoutMs; waited += 20) {
        if (pred()) return true;
        QTest::qWait(20);
    }
    return pred();
}

inline double wrap180(double d) {
    return std::remainder(d, 360.0);
}
