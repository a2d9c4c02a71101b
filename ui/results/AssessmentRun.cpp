#include "AssessmentRun.h"

#include "io/ModelError.h"
#include "post/AssessmentCase.h"
#include "run/Job.h"

#include <QCoreApplication>
#include <QFile>
#include <QObject>

#include <cmath>

static void initCatenaryRangesResources() { Q_INIT_RESOURCE(catenary); }

namespace catenary::ui {

namespace {
QString qs(const std::string& text) { return QString::fromStdString(text); }
} // namespace

post::RangeSpec bundledRanges() {
    initCatenaryRangesResources();
    QFile file(QStringLiteral(":/ranges/en50318-2002.json"));
    if (!file.open(QIODevice::ReadOnly)) {
        throw Error("the bundled ranges are missing from the application's resources");
    }
    return post::parseRanges(file.readAll().toStdString());
}

post::RangeSpec loadRangesFile(const QString& path) {
    if (path.isEmpty()) {
        return bundledRanges();
    }
    return post::loadRanges(path.toStdString());
}

std::string chooseCase(const post::RangeSpec& ranges, const Model& model, const std::string& caseName,
                       QString* why) {
    const post::CaseChoice choice = post::chooseCase(ranges, model, caseName);
    if (choice.name.empty() && why) {
        *why = choice.unknownCase
                   ? QObject::tr("The ranges file has no case '%1'.").arg(qs(caseName))
                   : QObject::tr("No case of the ranges file matches the train speed %1 km/h: choose one.")
                         .arg(choice.speedKmh, 0, 'f', 1);
    }
    return choice.name;
}

std::optional<post::Assessment> assessRun(const post::RangeSpec& ranges, const Model& model,
                                          const JobResult& result, const std::string& caseName, QString* why) {
    if (!result.contact || result.contact->pantographs.empty()) {
        if (why) {
            *why = QObject::tr("No contact analysis: the assessment needs a dynamic run with a train.");
        }
        return std::nullopt;
    }
    const std::string chosen = chooseCase(ranges, model, caseName, why);
    if (chosen.empty()) {
        return std::nullopt;
    }
    try {
        return post::assess(ranges, chosen, post::assessedValues(*result.contact));
    } catch (const std::exception& e) {
        if (why) {
            *why = QString::fromUtf8(e.what());
        }
        return std::nullopt;
    }
}

QString formatAssessedValue(const post::AssessmentRow& row) {
    return std::isnan(row.value) ? QObject::tr("not computed") : QString::number(row.value, 'f', 1);
}

QString formatRange(const post::AssessmentRow& row) {
    return QStringLiteral("%1 … %2").arg(row.lo, 0, 'g', 6).arg(row.hi, 0, 'g', 6);
}

} // namespace catenary::ui
