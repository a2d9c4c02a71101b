// (Runs under Xvfb: a shown main window creates the OpenGL 3D view.)
// Layout at the smallest supported window (1280x720) and below: the window takes exactly the
// size asked for (from 1024 px wide), and every editor of the model tree fits the editor panel:
// no horizontal scrolling, no field narrower than its size hint, every table header readable.
#include "EditorPanel.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ModelTree.h"
#include "UiTestSupport.h"

#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QHeaderView>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollBar>
#include <QTableWidget>
#include <QUndoStack>
#include <QTreeWidgetItemIterator>

#include <gtest/gtest.h>

#include <memory>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

std::unique_ptr<MainWindow> openWindow(const char* sample, int width, int height) {
    auto window = std::make_unique<MainWindow>();
    window->setInteractive(false);
    EXPECT_TRUE(window->openFile(samplePath(sample)));
    window->resize(width, height);
    window->show();
    settle(100);
    return window;
}

// Problems of the editor currently shown, one line each; empty when everything fits.
QStringList clippedWidgets(EditorPanel* editor) {
    QStringList problems;
    if (editor->horizontalScrollBar()->isVisible()) {
        problems << QStringLiteral("the editor scrolls horizontally");
    }
    QWidget* form = editor->widget();
    for (QWidget* w : form->findChildren<QWidget*>()) {
        if (!w->isVisibleTo(form)) {
            continue;
        }
        const bool field = qobject_cast<QLineEdit*>(w) || qobject_cast<QAbstractSpinBox*>(w) ||
                           qobject_cast<QComboBox*>(w) || qobject_cast<QPushButton*>(w) ||
                           qobject_cast<QCheckBox*>(w) || qobject_cast<QPlainTextEdit*>(w);
        if (field && qobject_cast<QLineEdit*>(w) && qobject_cast<QAbstractSpinBox*>(w->parentWidget())) {
            continue; // the line edit inside a spin box
        }
        const int right = w->mapTo(editor->viewport(), QPoint(w->width(), 0)).x();
        if (field && right > editor->viewport()->width()) {
            problems << QStringLiteral("%1 '%2' ends at %3 px, beyond the panel's %4 px")
                            .arg(QString::fromLatin1(w->metaObject()->className()), w->objectName())
                            .arg(right)
                            .arg(editor->viewport()->width());
        }
        if (field && w->width() < w->sizeHint().width()) {
            problems << QStringLiteral("%1 '%2': %3 px wide, needs %4")
                            .arg(QString::fromLatin1(w->metaObject()->className()), w->objectName())
                            .arg(w->width())
                            .arg(w->sizeHint().width());
        }
        if (const auto* table = qobject_cast<QTableWidget*>(w)) {
            const QHeaderView* header = table->horizontalHeader();
            const QFontMetrics metrics(header->font());
            for (int c = 0; c < table->columnCount(); ++c) {
                const QString text = table->horizontalHeaderItem(c)->text();
                for (const QString& line : text.split(QLatin1Char('\n'))) {
                    const int needed = metrics.horizontalAdvance(line) + 6;
                    if (header->sectionSize(c) < needed) {
                        problems << QStringLiteral("table '%1' column '%2': %3 px wide, needs %4")
                                        .arg(table->objectName(), line)
                                        .arg(header->sectionSize(c))
                                        .arg(needed);
                    }
                }
            }
            if (table->horizontalScrollBar()->isVisible()) {
                problems << QStringLiteral("table '%1' scrolls horizontally").arg(table->objectName());
            }
        }
    }
    return problems;
}

} // namespace

TEST(Layout, WindowTakesTheSizeAskedFor) {
    for (const QSize size : {QSize(1024, 640), QSize(1280, 720), QSize(1600, 900)}) {
        auto window = openWindow("dc-two-contact-wires.json", size.width(), size.height());
        QString widest; // the widgets that set the window's minimum width, for the message
        for (QWidget* w : window->findChildren<QWidget*>()) {
            if (w->minimumSizeHint().width() > size.width() / 2) {
                widest += QStringLiteral("\n  %1 '%2': %3 px").arg(QString::fromLatin1(w->metaObject()->className()),
                                                                   w->objectName()).arg(w->minimumSizeHint().width());
            }
        }
        EXPECT_EQ(window->size(), size) << "minimum " << window->minimumSizeHint().width() << " x "
                                        << window->minimumSizeHint().height() << widest.toStdString();
    }
}

TEST(Layout, EveryEditorFitsAt1280x720) {
    for (const char* sample : {"dc-two-contact-wires.json", "section-overlap.json", "simple-catenary.json"}) {
        auto window = openWindow(sample, 1280, 720);
        ModelTree* tree = window->tree();
        int editors = 0;
        for (QTreeWidgetItemIterator it(tree); *it; ++it) {
            tree->setCurrentItem(*it);
            settle(30);
            const QStringList problems = clippedWidgets(window->editor());
            EXPECT_TRUE(problems.isEmpty()) << sample << ", " << (*it)->text(0).toStdString() << ":\n  "
                                            << problems.join(QStringLiteral("\n  ")).toStdString();
            ++editors;
        }
        EXPECT_GT(editors, 15) << sample;
    }
}

TEST(Layout, DescriptionIsMultiLine) {
    auto window = openWindow("en50318-2002-250.json", 1280, 720);
    ASSERT_TRUE(window->tree()->select({ItemRef::Model}));
    settle(30);
    auto* description = window->editor()->findChild<QPlainTextEdit*>(QStringLiteral("model.description"));
    ASSERT_NE(description, nullptr);
    EXPECT_EQ(description->toPlainText().toStdString(), window->document()->model().description);
    EXPECT_GE(description->height(), 4 * description->fontMetrics().lineSpacing());
    // an edit of several lines reaches the model after a pause in typing, and undoes in one step
    const std::string before = window->document()->model().description;
    description->setPlainText(QStringLiteral("Line A, revision 2.\nSecond line."));
    EXPECT_TRUE(waitFor([&] { return window->document()->model().description == "Line A, revision 2.\nSecond line."; },
                        3000));
    window->document()->undoStack()->undo();
    EXPECT_TRUE(waitFor([&] { return window->document()->model().description == before; }, 3000));
}
