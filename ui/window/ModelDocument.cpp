#include "ModelDocument.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"

#include <QUndoCommand>
#include <QUndoStack>

namespace catenary::ui {

namespace {

// One edit: the model before and after, so undo and redo are exact.
class ModelEditCommand : public QUndoCommand {
public:
    ModelEditCommand(ModelDocument* document, const QString& text, Model before, Model after)
        : QUndoCommand(text), m_document(document), m_before(std::move(before)),
          m_after(std::move(after)) {}
    void undo() override { m_document->setModelFromUndo(m_before); }
    void redo() override { m_document->setModelFromUndo(m_after); }

private:
    ModelDocument* m_document;
    Model m_before;
    Model m_after;
};

} // namespace

QList<ModelProblem> validate(const Model& model) {
    QList<ModelProblem> problems;
    try {
        // serializeModel runs the cross-field checks, parseModel those of every field.
        parseModel(serializeModel(model));
        if (model.dynamics.enabled) {
            checkTrainOnLine(model);
        }
    } catch (const ModelError& e) {
        problems.push_back({QString::fromStdString(e.path().empty() ? "/" : e.path()),
                            QString::fromStdString(e.problem())});
    } catch (const std::exception& e) {
        problems.push_back({QStringLiteral("/"), QString::fromUtf8(e.what())});
    }
    return problems;
}

QList<ModelProblem> toProblems(const std::vector<RunWarning>& warnings) {
    QList<ModelProblem> list;
    for (const RunWarning& w : warnings) {
        list.push_back({QString::fromStdString(w.key), QString::fromStdString(w.message)});
    }
    return list;
}

ModelDocument::ModelDocument(QObject* parent) : QObject(parent), m_undo(new QUndoStack(this)) {
    connect(m_undo, &QUndoStack::cleanChanged, this,
            [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
    revalidate();
}

ModelDocument::~ModelDocument() = default;

void ModelDocument::reset(const Model& model, const QString& filePath) {
    m_model = model;
    m_undo->clear();
    m_undo->setClean();
    m_results.reset();
    setFilePath(filePath);
    revalidate();
    Q_EMIT modelChanged();
    Q_EMIT resultsChanged();
    Q_EMIT modifiedChanged(false);
}

void ModelDocument::edit(const QString& text, const std::function<void(Model&)>& change) {
    Model after = m_model;
    change(after);
    m_undo->push(new ModelEditCommand(this, text, m_model, std::move(after)));
}

void ModelDocument::setModelFromUndo(const Model& model) {
    m_model = model;
    if (m_results) {
        m_results.reset(); // results belong to the model they were computed from
        Q_EMIT resultsChanged();
    }
    revalidate();
    Q_EMIT modelChanged();
}

void ModelDocument::setFilePath(const QString& path) {
    if (path != m_filePath) {
        m_filePath = path;
        Q_EMIT filePathChanged(path);
    }
}

bool ModelDocument::isModified() const { return !m_undo->isClean(); }

void ModelDocument::setClean() { m_undo->setClean(); }

void ModelDocument::setResults(std::shared_ptr<const JobResult> results) {
    m_results = std::move(results);
    // The model's own warnings (also those of a dynamic run after a static one) and the results'.
    m_warnings = toProblems(modelWarnings(m_model));
    if (m_results) {
        m_warnings += toProblems(resultWarnings(m_model, *m_results));
    }
    Q_EMIT resultsChanged();
    Q_EMIT problemsChanged();
}

std::string ModelDocument::canonicalText() const { return serializeModel(m_model); }

void ModelDocument::save(const QString& path) {
    saveModel(m_model, path.toStdString());
    setFilePath(path);
    m_undo->setClean();
}

void ModelDocument::revalidate() {
    m_problems = validate(m_model);
    m_warnings = toProblems(modelWarnings(m_model));
    Q_EMIT problemsChanged();
}

} // namespace catenary::ui
