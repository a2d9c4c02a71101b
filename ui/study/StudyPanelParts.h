#pragma once
// Helpers shared by the Study page's files (StudyPanel.cpp, StudyPanelKeys.cpp).

#include "model/Model.h"
#include "study/Study.h"

#include <QDoubleSpinBox>
#include <QString>

#include <array>
#include <charconv>
#include <string>

namespace catenary::ui::studypanel {

inline QString qs(const std::string& text) { return QString::fromStdString(text); }

enum RangesChoice { NoRanges = 0, BundledRanges = 1, RangesFromFile = 2 };
enum ValueKind { ListOfValues = 0, RangeOfValues = 1 };
enum ModeChoice { GridMode = 0, ZipMode = 1, RandomMode = 2 };
inline constexpr int kMaxRangeCount = 1000;
inline constexpr int kMaxSamples = 100000;
inline constexpr int kMaxKeys = 8; // key rows the page offers
// Rows of a key's form: key, its value, kind, list, range (from, to, count), distribution.
inline constexpr int kKindRow = 2, kRangeRow = 4, kDistributionRow = 5;

// A parameter value of the study: the number as the shortest JSON text that reads back the same.
inline study::ParameterValue numberValue(double value) {
    std::array<char, 32> buffer{};
    // 12 digits drop the rounding of an evenly spaced range (0.1 + 2 * 0.1 -> 0.3), as the core does
    auto written = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general, 12);
    std::from_chars(buffer.data(), written.ptr, value);
    written = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return study::ParameterValue{std::string(buffer.data(), written.ptr), value};
}

inline QDoubleSpinBox* numberBox() {
    auto* box = new QDoubleSpinBox;
    box->setDecimals(6);
    box->setRange(-1e12, 1e12);
    box->setMinimumWidth(110);
    return box;
}

// The canonical JSON of the model; empty while it is invalid (no keys to offer then).
std::string canonicalOrEmpty(const Model& model);

} // namespace catenary::ui::studypanel
