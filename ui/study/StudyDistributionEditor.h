#pragma once
// The distribution of one key of a random study on the Study page: its kind (normal, uniform,
// lognormal, truncated normal, seed) and the numbers the kind takes, labelled per kind. The
// editor writes the study file's distribution object, which the core reads and checks.

#include "study/Study.h"

#include <QWidget>

#include <string>

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace catenary::ui {

class StudyDistributionEditor : public QWidget {
    Q_OBJECT
public:
    explicit StudyDistributionEditor(int index, QWidget* parent = nullptr);

    // The distribution object as JSON text ({"kind": "normal", "mean": 300, "sd": 5}).
    std::string json() const;
    void setDistribution(const study::Distribution& distribution);
    // Mean (or from/to) around a key's value in the model, when the editor still has its defaults.
    void suggestAround(double value);

private:
    void updateLabels();

    QComboBox* m_kind = nullptr;
    QDoubleSpinBox* m_boxes[4] = {};
    QLabel* m_labels[4] = {};
    bool m_touched = false; // the user or a study file set the numbers
};

} // namespace catenary::ui
