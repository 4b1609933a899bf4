#include <gtest/gtest.h>

#include <QTest>

#include "qt_app.hpp"
#include "ui/plot_panel.hpp"
#include "vehicle/series_store.hpp"

using namespace imu;

TEST(PlotPanel, ReadsTheStoreAndPauses) {
    qtApp();
    vehicle::SeriesStore store(1000);
    for (int i = 0; i < 500; ++i) store.append("a.x", i * 0.01, std::sin(i * 0.01));
    ui::PlotPanel panel(store, QStringLiteral("u"), 1.0, {{QStringLiteral("X"), "a.x", Qt::red}});
    panel.resize(600, 300);
    panel.show();
    QTest::qWait(50);
    panel.refresh(5.0);
    EXPECT_GT(panel.pointsShown(), 100);
    EXPECT_LE(panel.pointsShown(), 1200);
    panel.setPaused(true);
    store.append("a.x", 5.1, 0);
    panel.refresh(5.1);  // paused: keeps what it shows
    EXPECT_GT(panel.pointsShown(), 100);
}
