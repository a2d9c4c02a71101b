#pragma once
// Small helpers shared by the editor's pages (EditorLinePages.cpp, EditorSolverPages.cpp).

#include "model/Model.h"

#include <QLabel>
#include <QString>
#include <QStringList>

#include <string>

namespace catenary::ui::editor {

inline QString qs(const std::string& text) { return QString::fromStdString(text); }

// The wire names of one section (empty for a section index out of range) and of the model.
inline QStringList sectionWireNames(const Model& model, int section) {
    QStringList names;
    if (section >= 0 && section < static_cast<int>(model.sections.size())) {
        for (const WireSpec& wire : model.sections[section].wires) {
            names << qs(wire.name);
        }
    }
    return names;
}

inline QStringList allWireNames(const Model& model) {
    QStringList names;
    for (int s = 0; s < static_cast<int>(model.sections.size()); ++s) {
        names << sectionWireNames(model, s);
    }
    return names;
}

// A bold title above a group of fields.
inline QLabel* heading(const QString& text) {
    auto* label = new QLabel(QStringLiteral("<b>%1</b>").arg(text.toHtmlEscaped()));
    label->setContentsMargins(0, 8, 0, 2);
    return label;
}

} // namespace catenary::ui::editor
