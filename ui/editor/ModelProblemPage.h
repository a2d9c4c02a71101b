#pragma once
// Integrator comparison on the seed paper's model problems 1-3: runs the finite element model
// with the chosen integrators and damping and plots the FE curves over the exact solution.

#include "analytic/ModelProblemStudy.h"

#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;

namespace catenary::ui {

class ChartView;

class ModelProblemPage : public QWidget {
    Q_OBJECT
public:
    explicit ModelProblemPage(QWidget* parent = nullptr);

    void setProblem(int problem); // 1..3
    void setIntegrators(bool trapezoidal, bool dissipative, bool generalizedAlpha);
    void run();                   // asynchronous; `finished` or `failed` follow
    bool isRunning() const { return m_running; }
    ChartView* displacementChart() const { return m_displacement; }
    ChartView* velocityChart() const { return m_velocity; }
    QString errorText() const;

Q_SIGNALS:
    void finished();
    void failed(const QString& message);

private:
    struct Curve {
        QString label;
        analytic::StudyResult result;
    };
    void show(const std::vector<Curve>& curves);

    QComboBox* m_problem = nullptr;
    QCheckBox* m_schemes[3] = {};
    QComboBox* m_damping = nullptr;
    QPushButton* m_run = nullptr;
    ChartView* m_displacement = nullptr;
    ChartView* m_velocity = nullptr;
    QLabel* m_errors = nullptr;
    bool m_running = false;
};

// The directory of the bundled samples: next to the executable (share/catenary-studio/samples
// of the install prefix) or the source tree's samples/.
QString samplesDirectory();

} // namespace catenary::ui
