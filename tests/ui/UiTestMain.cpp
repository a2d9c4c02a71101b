// Entry point of the UI tests: a QApplication with the 3D view's surface format, settings and
// data directories isolated from the user's (QStandardPaths test mode).
#include <QApplication>
#include <QStandardPaths>
#include "LineView3D.h"

#include <gtest/gtest.h>

int main(int argc, char* argv[]) {
    catenary::ui::LineView3D::setDefaultSurfaceFormat();
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("CatenaryStudioTests"));
    QApplication::setApplicationName(QStringLiteral("catenary-studio-tests"));
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
