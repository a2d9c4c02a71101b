#include "DxfExport.h"

#include "fem/Mesh.h"
#include "run/Job.h"
#include "util/AtomicFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace catenary::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("DxfExport", text); }

std::string format(const char* pattern, double a) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, a);
    return buffer;
}

class Drawing {
public:
    Drawing(DL_Dxf& dxf, DL_WriterA& writer) : m_dxf(dxf), m_writer(writer) {}

    void line(const char* layer, double x1, double y1, double x2, double y2) {
        m_dxf.writeLine(m_writer, DL_LineData(x1, y1, 0.0, x2, y2, 0.0), attributes(layer));
        ++summary.lines;
    }
    void polyline(const char* layer, const std::vector<std::pair<double, double>>& points) {
        if (points.size() < 2) {
            return;
        }
        m_dxf.writePolyline(m_writer, DL_PolylineData(static_cast<int>(points.size()), 0, 0, 0), attributes(layer));
        for (const auto& [x, y] : points) {
            m_dxf.writeVertex(m_writer, DL_VertexData(x, y, 0.0, 0.0));
        }
        m_dxf.writePolylineEnd(m_writer);
        ++summary.polylines;
    }
    void text(const char* layer, double x, double y, double height, const std::string& value) {
        m_dxf.writeText(m_writer, DL_TextData(x, y, 0.0, x, y, 0.0, height, 1.0, 0, 0, 0, value, "standard", 0.0),
                        attributes(layer));
        ++summary.texts;
    }

    DxfSummary summary;

private:
    static DL_Attributes attributes(const char* layer) { return DL_Attributes(layer, 256, -1, "BYLAYER", 1.0); }
    DL_Dxf& m_dxf;
    DL_WriterA& m_writer;
};

void writeTables(DL_Dxf& dxf, DL_WriterA& dw, const std::vector<std::pair<std::string, int>>& layers) {
    dxf.writeHeader(dw);
    dw.dxfString(9, "$INSUNITS"); // drawing units: 6 = metres
    dw.dxfInt(70, 6);
    dw.dxfString(9, "$MEASUREMENT"); // metric
    dw.dxfInt(70, 1);
    dw.sectionEnd();
    dw.sectionTables();
    dxf.writeVPort(dw);
    dw.tableLinetypes(3);
    dxf.writeLinetype(dw, DL_LinetypeData("BYBLOCK", "", 0, 0, 0.0));
    dxf.writeLinetype(dw, DL_LinetypeData("BYLAYER", "", 0, 0, 0.0));
    dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Solid line", 0, 0, 0.0));
    dw.tableEnd();
    dw.tableLayers(static_cast<int>(layers.size()) + 1);
    dxf.writeLayer(dw, DL_LayerData("0", 0), DL_Attributes("", 7, 0, "CONTINUOUS", 1.0));
    for (const auto& [name, colour] : layers) {
        dxf.writeLayer(dw, DL_LayerData(name, 0), DL_Attributes("", colour, 0, "CONTINUOUS", 1.0));
    }
    dw.tableEnd();
    dw.tableStyle(1);
    dxf.writeStyle(dw, DL_StyleData("standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
    dw.tableEnd();
    dxf.writeView(dw);
    dxf.writeUcs(dw);
    dw.tableAppid(1);
    dxf.writeAppid(dw, "ACAD");
    dw.tableEnd();
    dxf.writeDimStyle(dw, 1.0, 1.0, 1.0, 1.0, 1.0);
    dxf.writeBlockRecord(dw);
    dw.tableEnd();
    dw.sectionEnd();
    dw.sectionBlocks();
    dxf.writeBlock(dw, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(dw, "*Model_Space");
    dxf.writeBlock(dw, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(dw, "*Paper_Space");
    dxf.writeBlock(dw, DL_BlockData("*Paper_Space0", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(dw, "*Paper_Space0");
    dw.sectionEnd();
}

// The title block: a frame of two columns, label and value, one row per entry; top left at (x, y).
void drawTitleBlock(Drawing& draw, const Model& model, const DxfOptions& options, double x, double y, double textHeight) {
    const ProjectInfo& p = model.project;
    const auto orDash = [](const std::string& text) { return text.empty() ? std::string("-") : text; };
    const std::pair<const char*, std::string> rows[] = {
        {"PROJECT", orDash(p.name)},
        {"LINE", orDash(p.line)},
        {"REVISION", orDash(p.revision)},
        {"AUTHOR", orDash(p.author)},
        {"DATE", orDash(p.date)},
        {"MODEL", model.name},
        {"UNITS", "metres; along the track 1:1, heights " + format("%g", options.verticalScale) +
                      ":1, lateral offsets " + format("%g", options.lateralScale) + ":1"},
    };
    const double rowHeight = 2.0 * textHeight;
    const double labelWidth = 12.0 * textHeight;
    const double width = 70.0 * textHeight;
    const double height = rowHeight * static_cast<double>(std::size(rows));
    draw.line("TITLE", x, y, x + width, y);
    draw.line("TITLE", x, y - height, x + width, y - height);
    draw.line("TITLE", x, y, x, y - height);
    draw.line("TITLE", x + width, y, x + width, y - height);
    draw.line("TITLE", x + labelWidth, y, x + labelWidth, y - height);
    double top = y;
    for (const auto& [label, value] : rows) {
        if (top < y) {
            draw.line("TITLE", x, top, x + width, top);
        }
        const double base = top - 0.5 * rowHeight - 0.5 * textHeight;
        draw.text("TITLE", x + 0.5 * textHeight, base, textHeight, label);
        draw.text("TITLE", x + labelWidth + 0.5 * textHeight, base, textHeight, value);
        top -= rowHeight;
    }
}

} // namespace

bool writeDxf(const QString& file, const Model& model, const JobResult* result, const DxfOptions& options,
              DxfSummary* summary, QString* error) {
    // geometry: the static state, else the design
    Mesh designMesh;
    const Mesh* mesh = nullptr;
    std::vector<Eigen::Vector3d> positions;
    if (result && result->statics.positions.size() == result->mesh.nodes.size()) {
        mesh = &result->mesh;
        positions = result->statics.positions;
    } else {
        try {
            designMesh = buildMesh(model);
        } catch (const std::exception& e) {
            if (error) {
                *error = tr("the model has no geometry to draw: %1").arg(QString::fromUtf8(e.what()));
            }
            return false;
        }
        mesh = &designMesh;
        for (const MeshNode& node : designMesh.nodes) {
            positions.push_back(node.design);
        }
    }

    // dxflib writes to a file of its own beside the target; the finished drawing then replaces
    // the target in one step (util/AtomicFile), so that no reader sees half a drawing.
    const QFileInfo target(file);
    const QString part = target.dir().filePath(QStringLiteral(".") + target.fileName() + QStringLiteral(".part"));
    DL_Dxf dxf;
    std::unique_ptr<DL_WriterA> writer(dxf.out(QFile::encodeName(part).constData(), DL_Codes::AC1015));
    if (!writer || writer->openFailed()) {
        if (error) {
            *error = tr("cannot write %1").arg(file);
        }
        return false;
    }
    DL_WriterA& dw = *writer;
    writeTables(dxf, dw, {{"WIRES", 5}, {"CONTACT", 1}, {"DROPPERS", 8}, {"SUPPORTS", 30}, {"TRACK", 3},
                          {"TEXT", 7}, {"TITLE", 7}});
    dw.sectionEntities();
    Drawing draw(dxf, dw);

    const double vs = options.verticalScale;
    const double ls = options.lateralScale;
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, zTop = 0.0;
    for (const Eigen::Vector3d& p : positions) {
        x0 = std::min(x0, p.x());
        x1 = std::max(x1, p.x());
        zTop = std::max(zTop, p.z());
    }
    if (x0 > x1) {
        x0 = 0.0;
        x1 = 1.0;
    }
    const double textHeight = std::clamp((x1 - x0) / 250.0, 0.5, 5.0);

    // ---- side view: z up (scaled), rail level at y = 0 ----
    draw.text("TEXT", x0, (zTop + 1.0) * vs + 2.0 * textHeight, 1.5 * textHeight,
              "SIDE VIEW  (heights " + format("%g", vs) + ":1, rail level at 0)");
    draw.line("TRACK", x0, 0.0, x1, 0.0);
    for (const MeshWire& wire : mesh->wires) {
        std::vector<std::pair<double, double>> points;
        for (int node : wire.nodes) {
            if (node >= 0 && node < static_cast<int>(positions.size())) {
                points.emplace_back(positions[node].x(), positions[node].z() * vs);
            }
        }
        draw.polyline(wire.role == WireRole::Contact ? "CONTACT" : "WIRES", points);
    }
    for (const MeshDropper& dropper : mesh->droppers) {
        if (dropper.upperNode < 0 || dropper.lowerNode < 0 || dropper.upperNode >= static_cast<int>(positions.size()) ||
            dropper.lowerNode >= static_cast<int>(positions.size())) {
            continue;
        }
        const Eigen::Vector3d& a = positions[dropper.upperNode];
        const Eigen::Vector3d& b = positions[dropper.lowerNode];
        draw.line("DROPPERS", a.x(), a.z() * vs, b.x(), b.z() * vs);
    }
    int spanNumber = 1;
    for (const std::vector<double>& xs : mesh->sectionSupportX) {
        for (size_t i = 0; i < xs.size(); ++i) {
            draw.line("SUPPORTS", xs[i], 0.0, xs[i], (zTop + 0.5) * vs);
            if (i + 1 < xs.size()) {
                draw.text("TEXT", 0.5 * (xs[i] + xs[i + 1]), (zTop + 0.7) * vs, textHeight,
                          "span " + std::to_string(spanNumber++));
            }
        }
    }

    // ---- plan view: lateral offsets (scaled) about the track axis ----
    const double planY = -15.0 * ls;
    draw.text("TEXT", x0, planY + 3.0 * ls + 2.0 * textHeight, 1.5 * textHeight,
              "PLAN VIEW  (lateral offsets " + format("%g", ls) + ":1, stagger of the contact wires)");
    draw.line("TRACK", x0, planY, x1, planY);
    for (const MeshWire& wire : mesh->wires) {
        if (wire.role != WireRole::Contact) {
            continue;
        }
        std::vector<std::pair<double, double>> points;
        for (int node : wire.nodes) {
            if (node >= 0 && node < static_cast<int>(positions.size())) {
                points.emplace_back(positions[node].x(), planY + positions[node].y() * ls);
            }
        }
        draw.polyline("CONTACT", points);
    }
    for (const std::vector<double>& xs : mesh->sectionSupportX) {
        for (double x : xs) {
            draw.line("SUPPORTS", x, planY - 2.5 * ls, x, planY + 2.5 * ls);
        }
    }

    // ---- dropper schedule ----
    double y = planY - 5.0 * ls;
    const double lineHeight = 1.8 * textHeight;
    draw.text("TEXT", x0, y, 1.5 * textHeight, "DROPPER SCHEDULE");
    y -= 1.5 * lineHeight;
    const double columns[] = {0.0, 12.0, 30.0, 50.0, 70.0, 95.0};
    const char* headers[] = {"section", "span", "x from support [m]", "x along track [m]", "cut length l0 [m]",
                             "static force [N]"};
    const double unit = textHeight;
    for (int c = 0; c < 6; ++c) {
        draw.text("TEXT", x0 + columns[c] * unit, y, textHeight, headers[c]);
    }
    y -= lineHeight;
    for (size_t d = 0; d < mesh->droppers.size(); ++d) {
        const MeshDropper& dropper = mesh->droppers[d];
        double support = dropper.x;
        if (dropper.section >= 0 && dropper.section < static_cast<int>(mesh->sectionSupportX.size())) {
            const std::vector<double>& xs = mesh->sectionSupportX[dropper.section];
            if (dropper.span >= 0 && dropper.span < static_cast<int>(xs.size())) {
                support = xs[dropper.span];
            }
        }
        std::string section = std::to_string(dropper.section + 1);
        if (dropper.section >= 0 && dropper.section < static_cast<int>(model.sections.size())) {
            section = model.sections[dropper.section].name;
        }
        const bool haveElement = dropper.element >= 0 && dropper.element < static_cast<int>(mesh->elements.size());
        const double length = haveElement ? mesh->elements[dropper.element].restLength : 0.0;
        std::string force = "-";
        if (result && haveElement && dropper.element < static_cast<int>(result->statics.elementForce.size())) {
            force = format("%.1f", result->statics.elementForce[dropper.element]);
        }
        const std::string cells[] = {section, std::to_string(dropper.span + 1), format("%.3f", dropper.x - support),
                                     format("%.3f", dropper.x), haveElement && length > 0.0 ? format("%.4f", length) : "-",
                                     force};
        for (int c = 0; c < 6; ++c) {
            draw.text("TEXT", x0 + columns[c] * unit, y, textHeight, cells[c]);
        }
        y -= lineHeight;
    }
    drawTitleBlock(draw, model, options, std::max(x0 + 115.0 * unit, x1 - 70.0 * textHeight), planY - 5.0 * ls,
                   textHeight);

    dw.sectionEnd();
    dxf.writeObjects(dw);
    dxf.writeObjectsEnd(dw);
    dw.dxfEOF();
    dw.close();
    if (summary) {
        *summary = draw.summary;
    }
    writer.reset();
    // dxflib starts the file with a 999 comment naming itself; begin with the header section instead
    QFile written(part);
    QByteArray data;
    if (written.open(QIODevice::ReadOnly)) {
        data = written.readAll();
        written.close();
    }
    written.remove();
    if (data.startsWith("999\n")) {
        const qsizetype end = data.indexOf('\n', 4);
        data.remove(0, end + 1);
    }
    if (data.isEmpty()) {
        if (error) {
            *error = tr("cannot write %1").arg(file);
        }
        return false;
    }
    try {
        writeFileAtomically(QFile::encodeName(file).toStdString(), std::string_view(data.constData(), data.size()));
    } catch (const std::exception& e) {
        if (error) {
            *error = QString::fromUtf8(e.what());
        }
        return false;
    }
    return true;
}

} // namespace catenary::ui
