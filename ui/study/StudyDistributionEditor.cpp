#include "StudyDistributionEditor.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>

#include <array>
#include <charconv>
#include <cmath>

namespace catenary::ui {
namespace {

enum Kind { Normal = 0, Uniform, Lognormal, TruncatedNormal, Seed };

// The keys of each kind in the editor's four boxes (null: the box is hidden); from and to keep
// their boxes across kinds.
const std::array<std::array<const char*, 4>, 5> kKeys{{{"mean", "sd", nullptr, nullptr},
                                                      {nullptr, nullptr, "from", "to"},
                                                      {"mu", "sigma", nullptr, nullptr},
                                                      {"mean", "sd", "from", "to"},
                                                      {nullptr, nullptr, nullptr, nullptr}}};

std::string jsonNumber(double v) {
    std::array<char, 32> buffer{};
    const auto written = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
    return std::string(buffer.data(), written.ptr);
}

} // namespace

StudyDistributionEditor::StudyDistributionEditor(int index, QWidget* parent) : QWidget(parent) {
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    m_kind = new QComboBox;
    m_kind->setObjectName(QStringLiteral("studyDistribution%1").arg(index + 1));
    m_kind->addItems({tr("normal"), tr("uniform"), tr("lognormal"), tr("truncated normal"),
                      tr("seed (an integer per sample)")});
    grid->addWidget(m_kind, 0, 0, 1, 4);
    for (int k = 0; k < 4; ++k) {
        m_labels[k] = new QLabel;
        m_boxes[k] = new QDoubleSpinBox;
        m_boxes[k]->setDecimals(6);
        m_boxes[k]->setRange(-1e12, 1e12);
        m_boxes[k]->setMinimumWidth(100);
        m_boxes[k]->setObjectName(QStringLiteral("studyDistribution%1Value%2").arg(index + 1).arg(k + 1));
        grid->addWidget(m_labels[k], 1 + k / 2, 2 * (k % 2));
        grid->addWidget(m_boxes[k], 1 + k / 2, 2 * (k % 2) + 1);
        connect(m_boxes[k], &QDoubleSpinBox::editingFinished, this, [this] { m_touched = true; });
    }
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    m_boxes[1]->setValue(1.0);
    connect(m_kind, &QComboBox::currentIndexChanged, this, &StudyDistributionEditor::updateLabels);
    updateLabels();
}

void StudyDistributionEditor::updateLabels() {
    const auto& keys = kKeys[static_cast<std::size_t>(std::max(0, m_kind->currentIndex()))];
    for (std::size_t k = 0; k < 4; ++k) {
        const bool used = keys[k] != nullptr;
        m_labels[k]->setVisible(used);
        m_boxes[k]->setVisible(used);
        if (used) {
            const QString key = QString::fromLatin1(keys[k]);
            m_labels[k]->setText(key == QLatin1String("sd")      ? tr("sd")
                                 : key == QLatin1String("mu")    ? tr("μ of ln")
                                 : key == QLatin1String("sigma") ? tr("σ of ln")
                                                                 : tr(keys[k]));
        }
    }
}

std::string StudyDistributionEditor::json() const {
    static const std::array<const char*, 5> kinds{"normal", "uniform", "lognormal", "truncated_normal", "seed"};
    const auto kind = static_cast<std::size_t>(std::max(0, m_kind->currentIndex()));
    std::string text = std::string("{\"kind\": \"") + kinds[kind] + "\"";
    for (std::size_t k = 0; k < 4; ++k) {
        if (kKeys[kind][k]) {
            text += std::string(", \"") + kKeys[kind][k] + "\": " + jsonNumber(m_boxes[k]->value());
        }
    }
    return text + "}";
}

void StudyDistributionEditor::setDistribution(const study::Distribution& d) {
    using K = study::DistributionKind;
    const int kind = d.kind == K::Normal ? Normal
                     : d.kind == K::Uniform ? Uniform
                     : d.kind == K::Lognormal ? Lognormal
                     : d.kind == K::TruncatedNormal ? TruncatedNormal
                                                    : Seed;
    m_kind->setCurrentIndex(kind);
    const std::array<std::array<double, 4>, 5> values{{{d.mean, d.sd, 0.0, 0.0},
                                                      {0.0, 0.0, d.from, d.to},
                                                      {d.mu, d.sigma, 0.0, 0.0},
                                                      {d.mean, d.sd, d.from, d.to},
                                                      {0.0, 0.0, 0.0, 0.0}}};
    for (std::size_t k = 0; k < 4; ++k) {
        m_boxes[k]->setValue(values[static_cast<std::size_t>(kind)][k]);
    }
    m_touched = true;
}

void StudyDistributionEditor::suggestAround(double value) {
    if (m_touched || !std::isfinite(value)) {
        return;
    }
    // Mean: the model's value, sd: 1 % of it; the same as a +-2 % interval for the others.
    const double spread = std::abs(value) > 0.0 ? 0.01 * std::abs(value) : 1.0;
    m_boxes[0]->setValue(value); // lognormal's mu and sigma share these boxes: set by hand
    m_boxes[1]->setValue(spread);
    m_boxes[2]->setValue(value - 2.0 * spread);
    m_boxes[3]->setValue(value + 2.0 * spread);
}

} // namespace catenary::ui
