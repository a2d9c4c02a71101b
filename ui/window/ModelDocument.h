#pragma once
// The open model of the application: the data, its file, the undo history of every edit, the
// current validation problems and the results of the last run (kept in memory with the model).

#include "model/Model.h"
#include "run/Job.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>

class QUndoStack;

namespace catenary::ui {

struct ModelProblem {
    QString path;    // JSON pointer of the offending field (canonical text)
    QString message; // what is wrong
};

class ModelDocument : public QObject {
    Q_OBJECT
public:
    explicit ModelDocument(QObject* parent = nullptr);
    ~ModelDocument() override;

    const Model& model() const { return m_model; }
    // Replaces the whole model without undo history (new, open, recovery).
    void reset(const Model& model, const QString& filePath);
    // Applies an edit as one undoable command. `text` names it in the Edit menu.
    void edit(const QString& text, const std::function<void(Model&)>& change);
    // Sets the model as an undo step (used by the undo commands themselves).
    void setModelFromUndo(const Model& model);

    QUndoStack* undoStack() const { return m_undo; }
    QString filePath() const { return m_filePath; }
    void setFilePath(const QString& path);
    bool isModified() const;
    void setClean();

    // Validation of the current model: empty when it can be saved and run.
    const QList<ModelProblem>& problems() const { return m_problems; }
    bool isValid() const { return m_problems.isEmpty(); }
    // Warnings (run/Warnings.h): the model's own while editing, and after a run also those of
    // its results. They do not stop a run.
    const QList<ModelProblem>& warnings() const { return m_warnings; }

    // Results of the last run of this model (null when none or the model changed since).
    std::shared_ptr<const JobResult> results() const { return m_results; }
    void setResults(std::shared_ptr<const JobResult> results);

    // Canonical JSON text of the model (throws ModelError when invalid).
    std::string canonicalText() const;
    void save(const QString& path); // throws catenary::Error

Q_SIGNALS:
    void modelChanged();
    void problemsChanged();
    void resultsChanged();
    void filePathChanged(const QString& path);
    void modifiedChanged(bool modified);

private:
    void revalidate();

    Model m_model;
    QString m_filePath;
    QUndoStack* m_undo = nullptr;
    QList<ModelProblem> m_problems;
    QList<ModelProblem> m_warnings;
    std::shared_ptr<const JobResult> m_results;
};

// Validates a model as the file format does (field ranges and cross-field rules), and as a
// dynamic run does before it starts (a train that never reaches the line).
QList<ModelProblem> validate(const Model& model);

// The warnings as problems list entries (path = key).
QList<ModelProblem> toProblems(const std::vector<RunWarning>& warnings);

} // namespace catenary::ui
