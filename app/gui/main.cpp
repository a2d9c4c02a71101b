// catenary-studio [MODEL.json] [--run] [--screenshot FILE.png]
#include "MainWindow.h"
#include "ModelDocument.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QEventLoop>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>
#include <exception>

int main(int argc, char* argv[]) {
    // VTK renders into the Qt OpenGL widget: a 3.2 core profile with a depth buffer.
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("CatenaryStudio"));
    QApplication::setApplicationName(QStringLiteral("catenary-studio"));
    QApplication::setApplicationDisplayName(QStringLiteral("Catenary Studio"));
    QApplication::setApplicationVersion(QStringLiteral(CATENARY_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Design and dynamic simulation of overhead contact lines"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("model"), QStringLiteral("Model file (.json) to open"),
                                 QStringLiteral("[MODEL.json]"));
    const QCommandLineOption runOption(QStringLiteral("run"), QStringLiteral("Run the model after loading it"));
    const QCommandLineOption screenshotOption(
        QStringLiteral("screenshot"), QStringLiteral("Save the window as PNG once loaded (and run), then exit"),
        QStringLiteral("FILE.png"));
    parser.addOption(runOption);
    parser.addOption(screenshotOption);
    parser.process(app);

    try {
        catenary::ui::MainWindow window;
        const bool batch = parser.isSet(screenshotOption);
        window.setInteractive(!batch);
        window.show();
        if (!batch) {
            window.offerRecovery();
        }
        bool ok = true;
        const QStringList files = parser.positionalArguments();
        if (!files.isEmpty()) {
            ok = window.openFile(files.front());
        }
        if (ok && parser.isSet(runOption)) {
            QEventLoop loop;
            bool succeeded = false;
            QObject::connect(&window, &catenary::ui::MainWindow::runFinished, &loop, [&](bool result) {
                succeeded = result;
                loop.quit();
            });
            const bool dynamics = window.document()->model().dynamics.enabled;
            if (window.startRun(dynamics)) {
                loop.exec();
            }
            ok = succeeded;
            if (!ok) {
                std::fprintf(stderr, "catenary-studio: the run did not succeed\n");
            }
        }
        if (batch) {
            // let the window lay out and the 3D view render before grabbing
            QEventLoop settle;
            QTimer::singleShot(300, &settle, &QEventLoop::quit);
            settle.exec();
            const QString file = parser.value(screenshotOption);
            if (!window.saveScreenshot(file)) {
                std::fprintf(stderr, "catenary-studio: cannot write %s\n", qPrintable(file));
                return 2;
            }
            return ok ? 0 : 1;
        }
        return QApplication::exec();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "catenary-studio: %s\n", e.what());
        QMessageBox::critical(nullptr, QStringLiteral("Catenary Studio"), QString::fromUtf8(e.what()));
        return 1;
    } catch (...) {
        std::fprintf(stderr, "catenary-studio: unknown error\n");
        return 1;
    }
}
