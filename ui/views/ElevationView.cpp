#include "ElevationView.h"

#include "FrameCaption.h"
#include "PantographTrack.h"

#include "fem/Mesh.h"
#include "run/Job.h"

#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>

namespace catenary::ui {

namespace {

constexpr int kLeft = 58, kRight = 14, kTop = 30, kBottom = 34; // px, margins of the plot
const QColor kMessenger(30, 60, 140);
const QColor kContact(150, 30, 30);
const QColor kOther(90, 90, 90);
const QColor kStitch(140, 50, 170);
const QColor kAuxiliary(0, 130, 150);

QColor wireColour(WireRole role) {
    switch (role) {
    case WireRole::Contact: return kContact;
    case WireRole::Messenger: return kMessenger;
    case WireRole::Stitch: return kStitch;
    case WireRole::Auxiliary: return kAuxiliary;
    }
    return kOther;
}
const QColor kDropper(110, 110, 110);
const QColor kSlack(240, 130, 0);
const QColor kEnvelope(0, 150, 90);
const QColor kHead(200, 0, 0);
const QColor kScale(20, 20, 20);

// Contact wires after the first: colours and dashes that show through the first one when they
// are drawn on top of it (two wires side by side have the same elevation).
struct ContactStyle {
    QColor colour;
    Qt::PenStyle style;
    double width; // px
};
const ContactStyle kContactStyles[] = {{kContact, Qt::SolidLine, 2.8},
                                       {QColor(210, 0, 170), Qt::DashLine, 1.6}, // not the slack droppers' orange
                                       {QColor(0, 150, 220), Qt::DotLine, 1.6},
                                       {QColor(120, 120, 0), Qt::DashDotLine, 1.6}};

QRectF plotRect(const QSize& size) {
    return QRectF(kLeft, kTop, std::max(10, size.width() - kLeft - kRight), std::max(10, size.height() - kTop - kBottom));
}

double niceStep(double range, int ticks) {
    const double raw = range / std::max(1, ticks);
    const double p = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-12))));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (m * p >= raw) {
            return m * p;
        }
    }
    return 10.0 * p;
}

} // namespace

struct ElevationView::Scene {
    std::shared_ptr<const JobResult> result;
    Mesh ownMesh;
    const Mesh* mesh = nullptr;
    std::vector<Eigen::Vector3d> positions; // m, static (or design) position of every node
    double xMin = 0.0, xMax = 1.0;          // m, extent of the line
    std::optional<double> analysisFrom, analysisTo; // m, the model's analysis section
    std::vector<int> contactIndex;          // per mesh wire: the contact wire's number by name, -1 other roles
    std::vector<QString> contactNames;      // distinct contact wire names, in the order of the mesh

    const DynamicResult* dynamics() const {
        return result && result->dynamics ? &*result->dynamics : nullptr;
    }
    int frames() const {
        const DynamicResult* d = dynamics();
        return d && d->frameNodes == static_cast<int>(positions.size()) ? static_cast<int>(d->frameTimes.size()) : 0;
    }
    double uz(int node, int frame) const {
        if (frame < 0 || frame >= frames()) {
            return 0.0;
        }
        const DynamicResult& d = *dynamics();
        return static_cast<double>(
            d.frameUz[static_cast<std::size_t>(frame) * positions.size() + static_cast<std::size_t>(node)]);
    }
};

ElevationView::ElevationView(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("elevationView"));
    setMinimumSize(240, 140);
    setMouseTracking(false);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Elevation: wheel zooms along the track, drag pans, double click shows the whole line, "
                  "a click shows the frame where the leading pantograph is there"));
}

void ElevationView::setScene(const Model& model, std::shared_ptr<const JobResult> result) {
    auto scene = std::make_shared<Scene>();
    scene->result = std::move(result);
    if (scene->result) {
        scene->mesh = &scene->result->mesh;
        scene->positions = scene->result->statics.positions;
    } else {
        try {
            scene->ownMesh = buildMesh(model);
            scene->mesh = &scene->ownMesh;
        } catch (const std::exception&) {
            scene->mesh = nullptr; // an invalid model has no geometry to show
        }
    }
    if (scene->mesh && scene->positions.size() != scene->mesh->nodes.size()) {
        scene->positions.clear();
        for (const MeshNode& node : scene->mesh->nodes) {
            scene->positions.push_back(node.design);
        }
    }
    if (!scene->positions.empty()) {
        auto [lo, hi] = std::minmax_element(scene->positions.begin(), scene->positions.end(),
                                            [](const auto& a, const auto& b) { return a.x() < b.x(); });
        scene->xMin = lo->x();
        scene->xMax = std::max(lo->x() + 1.0, hi->x());
    }
    scene->analysisFrom = model.analysis.from;
    scene->analysisTo = model.analysis.to;
    if (scene->mesh) {
        for (const MeshWire& wire : scene->mesh->wires) {
            int index = -1;
            if (wire.role == WireRole::Contact) {
                const QString name = QString::fromStdString(wire.name);
                auto it = std::find(scene->contactNames.begin(), scene->contactNames.end(), name);
                index = static_cast<int>(it - scene->contactNames.begin());
                if (it == scene->contactNames.end()) {
                    scene->contactNames.push_back(name);
                }
            }
            scene->contactIndex.push_back(index);
        }
    }
    m_scene = scene->mesh ? std::move(scene) : nullptr;
    m_frame = -1;
    m_exaggeration = m_scene && m_scene->result ? defaultExaggeration(*m_scene->result) : 1.0;
    Q_EMIT exaggerationChanged(m_exaggeration);
    showWholeLine();
}

bool ElevationView::hasScene() const { return m_scene != nullptr; }

int ElevationView::frameCount() const { return m_scene ? m_scene->frames() : 0; }

double ElevationView::frameTime(int frame) const {
    if (frame < 0 || frame >= frameCount()) {
        return 0.0;
    }
    return m_scene->dynamics()->frameTimes[static_cast<std::size_t>(frame)];
}

int ElevationView::frame() const { return m_frame; }

void ElevationView::setFrame(int frame) {
    m_frame = std::clamp(frame, -1, frameCount() - 1);
    followFrame();
    update();
}

void ElevationView::setExaggeration(double factor) {
    if (factor == m_exaggeration) {
        return;
    }
    m_exaggeration = std::max(0.0, factor);
    fitHeights();
    update();
    Q_EMIT exaggerationChanged(m_exaggeration);
}

double ElevationView::exaggeration() const { return m_exaggeration; }

double ElevationView::defaultExaggeration(const JobResult& result) {
    if (!result.dynamics || result.dynamics->frameNodes != static_cast<int>(result.statics.positions.size())) {
        return 1.0;
    }
    const DynamicResult& d = *result.dynamics;
    const auto nodes = static_cast<std::size_t>(d.frameNodes);
    // smallest ratio of static dropper height to its shortening in any frame
    double ratio = std::numeric_limits<double>::infinity();
    for (const MeshDropper& dropper : result.mesh.droppers) {
        const auto upper = static_cast<std::size_t>(dropper.upperNode);
        const auto lower = static_cast<std::size_t>(dropper.lowerNode);
        const double gap = result.statics.positions[upper].z() - result.statics.positions[lower].z();
        for (std::size_t f = 0; f < d.frameTimes.size(); ++f) {
            const double shortening =
                static_cast<double>(d.frameUz[f * nodes + lower]) - static_cast<double>(d.frameUz[f * nodes + upper]);
            if (shortening > 0.0) {
                ratio = std::min(ratio, gap / shortening);
            }
        }
    }
    for (double factor : {500.0, 200.0, 100.0, 50.0, 20.0, 10.0, 5.0, 2.0}) {
        if (factor < 0.5 * ratio) {
            return factor;
        }
    }
    return 1.0; // true scale: what is drawn is what the run computed
}

int ElevationView::largestUpliftFrame(double* upliftM) const {
    int best = -1;
    double largest = -std::numeric_limits<double>::infinity();
    if (!m_scene || frameCount() == 0) {
        return best;
    }
    const Scene& s = *m_scene;
    const double from = s.analysisFrom.value_or(-std::numeric_limits<double>::infinity());
    const double to = s.analysisTo.value_or(std::numeric_limits<double>::infinity());
    std::vector<int> nodes; // contact-wire nodes in the analysis section
    for (const MeshWire& wire : s.mesh->wires) {
        if (wire.role == WireRole::Contact) {
            for (int node : wire.nodes) {
                const double x = s.positions[static_cast<std::size_t>(node)].x();
                if (x >= from && x <= to) {
                    nodes.push_back(node);
                }
            }
        }
    }
    for (int f = 0; f < frameCount(); ++f) {
        for (int node : nodes) {
            const double uz = s.uz(node, f);
            if (uz > largest) {
                largest = uz;
                best = f;
            }
        }
    }
    if (upliftM) {
        *upliftM = best >= 0 ? largest : 0.0;
    }
    return best;
}

QPen ElevationView::wirePen(int wire) const {
    if (!m_scene || wire < 0 || wire >= static_cast<int>(m_scene->contactIndex.size())) {
        return QPen(kOther, 1.8);
    }
    const int contact = m_scene->contactIndex[static_cast<std::size_t>(wire)];
    if (contact < 0) {
        return QPen(wireColour(m_scene->mesh->wires[static_cast<std::size_t>(wire)].role), 1.8);
    }
    const ContactStyle& style = kContactStyles[static_cast<std::size_t>(contact) % std::size(kContactStyles)];
    // one contact wire: the plain width of the other wires
    return QPen(style.colour, m_scene->contactNames.size() > 1 ? style.width : 1.8, style.style);
}

double ElevationView::pixelsPerMm(const QSize& size) const {
    return plotRect(size).height() / (m_zHigh - m_zLow) * m_exaggeration / 1000.0;
}

double ElevationView::scaleBarMm(const QSize& size) const {
    const double perMm = pixelsPerMm(size);
    if (!m_scene || !(perMm > 0.0)) {
        return 0.0;
    }
    const double longest = 0.25 * plotRect(size).height();
    double chosen = 0.0;
    for (double mm : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0}) {
        if (mm * perMm <= longest) {
            chosen = mm;
        }
    }
    return chosen;
}

QString ElevationView::heightAxisTitle() { return tr("static height z [m]"); }

void ElevationView::setXRange(double x0, double x1) {
    if (!(x1 > x0)) {
        return;
    }
    m_x0 = x0;
    m_x1 = x1;
    update();
}

std::pair<double, double> ElevationView::xRange() const { return {m_x0, m_x1}; }

void ElevationView::showWholeLine() {
    m_follow = false;
    if (m_scene) {
        const double pad = 0.01 * (m_scene->xMax - m_scene->xMin);
        m_x0 = m_scene->xMin - pad;
        m_x1 = m_scene->xMax + pad;
    } else {
        m_x0 = 0.0;
        m_x1 = 1.0;
    }
    fitHeights();
    update();
}

void ElevationView::setFollowPantograph(bool on, double followWidth) {
    m_follow = on;
    m_followWidth = std::max(1.0, followWidth);
    if (on) {
        followFrame();
    } else {
        showWholeLine();
    }
    update();
}

void ElevationView::followFrame() {
    double x = 0.0, z = 0.0;
    if (m_follow && m_scene && m_scene->dynamics() &&
        pantographHead(leadingPantograph(*m_scene->dynamics()), m_frame, x, z)) {
        m_x0 = x - 0.5 * m_followWidth;
        m_x1 = x + 0.5 * m_followWidth;
    }
}

// Heights shown: every wire's static height, widened by the exaggerated envelope, with room
// above for the span numbers and below for the pantograph.
void ElevationView::fitHeights() {
    if (!m_scene || m_scene->positions.empty()) {
        m_zLow = 0.0;
        m_zHigh = 1.0;
        return;
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Eigen::Vector3d& p : m_scene->positions) {
        lo = std::min(lo, p.z());
        hi = std::max(hi, p.z());
    }
    if (const DynamicResult* d = m_scene->dynamics()) {
        // the envelope as drawn: each node's static height plus its exaggerated extremes
        for (const WireEnvelope& e : d->envelopes) {
            const int w = m_scene->mesh->findWire(e.wire);
            if (w < 0 || m_scene->mesh->wires[static_cast<std::size_t>(w)].nodes.size() != e.x.size()) {
                continue;
            }
            const std::vector<int>& nodes = m_scene->mesh->wires[static_cast<std::size_t>(w)].nodes;
            for (std::size_t i = 0; i < e.x.size(); ++i) {
                const double z = m_scene->positions[static_cast<std::size_t>(nodes[i])].z();
                lo = std::min(lo, z + m_exaggeration * e.minUz[i]);
                hi = std::max(hi, z + m_exaggeration * e.maxUz[i]);
            }
        }
        // every wire in every frame (the messenger rises with the contact wire, beyond its envelope)
        const std::size_t nodes = m_scene->positions.size();
        for (int f = 0; f < m_scene->frames(); ++f) {
            const float* uz = d->frameUz.data() + static_cast<std::size_t>(f) * nodes;
            for (std::size_t n = 0; n < nodes; ++n) {
                const double z = m_scene->positions[n].z() + m_exaggeration * static_cast<double>(uz[n]);
                lo = std::min(lo, z);
                hi = std::max(hi, z);
            }
        }
    }
    const double range = std::max(0.5, hi - lo);
    m_zLow = lo - 0.15 * range;  // the pantograph's frame below the lowest wire
    m_zHigh = hi + 0.1 * range; // the span numbers and the pantograph's head above the highest
}

double ElevationView::drawnZ(int node, int frame) const {
    if (!m_scene || node < 0 || node >= static_cast<int>(m_scene->positions.size())) {
        return 0.0;
    }
    return m_scene->positions[static_cast<std::size_t>(node)].z() + m_exaggeration * m_scene->uz(node, frame);
}

QPointF ElevationView::toPixel(double x, double z, const QSize& size) const {
    const QRectF r = plotRect(size);
    return {r.left() + (x - m_x0) / (m_x1 - m_x0) * r.width(), r.bottom() - (z - m_zLow) / (m_zHigh - m_zLow) * r.height()};
}

double ElevationView::xAtPixel(double px, const QSize& size) const {
    const QRectF r = plotRect(size);
    return m_x0 + (px - r.left()) / r.width() * (m_x1 - m_x0);
}

std::vector<int> ElevationView::slackDroppers(int frame) const {
    std::vector<int> out;
    if (!m_scene || frame < 0 || frame >= frameCount()) {
        return out;
    }
    const DynamicResult& d = *m_scene->dynamics();
    const std::size_t count = m_scene->mesh->droppers.size();
    if (d.frameSlack.size() != d.frameTimes.size() * count) {
        return out;
    }
    for (std::size_t i = 0; i < count; ++i) {
        if (d.frameSlack[static_cast<std::size_t>(frame) * count + i] != 0) {
            out.push_back(static_cast<int>(i));
        }
    }
    return out;
}

int ElevationView::pantographCount() const {
    return m_scene && m_scene->dynamics() ? static_cast<int>(m_scene->dynamics()->pantographs.size()) : 0;
}

// Static height of the first contact wire at x; `fallback` off the wire.
double ElevationView::staticContactHeight(double x, double fallback) const {
    const Mesh& mesh = *m_scene->mesh;
    for (int w = 0; w < static_cast<int>(mesh.wires.size()); ++w) {
        if (mesh.wires[static_cast<std::size_t>(w)].role != WireRole::Contact) {
            continue;
        }
        int segment = 0;
        double weight = 0.0;
        if (mesh.locate(w, x, segment, weight)) {
            const std::vector<int>& nodes = mesh.wires[static_cast<std::size_t>(w)].nodes;
            const auto a = static_cast<std::size_t>(nodes[static_cast<std::size_t>(segment)]);
            const auto b = static_cast<std::size_t>(nodes[static_cast<std::size_t>(segment) + 1]);
            return (1.0 - weight) * m_scene->positions[a].z() + weight * m_scene->positions[b].z();
        }
    }
    return fallback;
}

bool ElevationView::pantographHead(int index, int frame, double& x, double& z) const {
    if (index < 0 || index >= pantographCount()) {
        return false;
    }
    const PantographAt at = pantographAt(*m_scene->dynamics(), index, frameTime(frame));
    const double zs = staticContactHeight(at.x, at.headZ);
    x = at.x;
    z = frame >= 0 ? zs + m_exaggeration * (at.headZ - zs) : zs; // the head moves like the wire
    return true;
}

QImage ElevationView::renderFrame(int frame, const QSize& size) {
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    ElevationView copy; // the frame's own window when following, this view's otherwise
    copy.m_scene = m_scene;
    copy.m_exaggeration = m_exaggeration;
    copy.m_x0 = m_x0;
    copy.m_x1 = m_x1;
    copy.m_zLow = m_zLow;
    copy.m_zHigh = m_zHigh;
    copy.m_follow = m_follow;
    copy.m_followWidth = m_followWidth;
    copy.m_frame = std::clamp(frame, -1, frameCount() - 1);
    copy.followFrame();
    copy.paint(painter, size, copy.m_frame);
    return image;
}

void ElevationView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), Qt::white);
    paint(painter, size(), m_frame);
}

void ElevationView::paint(QPainter& painter, const QSize& size, int frame) const {
    if (!m_scene) {
        painter.setPen(Qt::darkGray);
        painter.drawText(QRect(QPoint(0, 0), size), Qt::AlignCenter, tr("No line to show"));
        return;
    }
    paintGrid(painter, size);
    painter.save();
    painter.setClipRect(plotRect(size));
    paintWires(painter, size, frame);
    paintPantographs(painter, size, frame);
    painter.restore();
    paintLegend(painter, size, frame);
    paintScaleBar(painter, size);
}

// Axes with heights (m) and positions (m), supports as dashed lines with the span numbers.
void ElevationView::paintGrid(QPainter& painter, const QSize& size) const {
    const QRectF r = plotRect(size);
    painter.setPen(QPen(QColor(200, 200, 200), 1.0));
    painter.drawRect(r);
    const double zStep = niceStep(m_zHigh - m_zLow, 5);
    painter.setPen(QPen(QColor(225, 225, 225), 1.0, Qt::DotLine));
    for (double z = std::ceil(m_zLow / zStep) * zStep; z <= m_zHigh; z += zStep) {
        const double y = toPixel(m_x0, z, size).y();
        painter.setPen(QPen(QColor(225, 225, 225), 1.0, Qt::DotLine));
        painter.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
        painter.setPen(Qt::black);
        painter.drawText(QRectF(0, y - 8, kLeft - 4, 16), Qt::AlignRight | Qt::AlignVCenter,
                         QString::number(z, 'f', std::max(0, static_cast<int>(-std::floor(std::log10(zStep) + 1e-9)))));
    }
    const double xStep = niceStep(m_x1 - m_x0, std::max(2, static_cast<int>(r.width() / 90)));
    for (double x = std::ceil(m_x0 / xStep) * xStep; x <= m_x1; x += xStep) {
        const double px = toPixel(x, m_zLow, size).x();
        painter.setPen(Qt::black);
        painter.drawLine(QPointF(px, r.bottom()), QPointF(px, r.bottom() + 4));
        painter.drawText(QRectF(px - 40, r.bottom() + 4, 80, 14), Qt::AlignCenter, QString::number(x, 'f', 0));
    }
    painter.drawText(QRectF(r.left(), r.bottom() + 18, r.width(), 14), Qt::AlignCenter, tr("x along the track [m]"));
    painter.save();
    painter.translate(11, r.center().y());
    painter.rotate(-90);
    painter.drawText(QRectF(-90, -8, 180, 16), Qt::AlignCenter, heightAxisTitle());
    painter.restore();
    // supports and span numbers
    painter.save();
    painter.setClipRect(r.adjusted(0, -kTop, 0, 0));
    int number = 1;
    for (const std::vector<double>& xs : m_scene->mesh->sectionSupportX) {
        for (std::size_t i = 0; i < xs.size(); ++i) {
            const double px = toPixel(xs[i], m_zLow, size).x();
            painter.setPen(QPen(QColor(165, 150, 130), 1.0, Qt::DashLine)); // not the slack droppers' orange
            painter.drawLine(QPointF(px, r.top()), QPointF(px, r.bottom()));
            if (i + 1 < xs.size()) {
                const double mid = toPixel(0.5 * (xs[i] + xs[i + 1]), m_zLow, size).x();
                painter.setPen(QColor(60, 60, 60));
                painter.drawText(QRectF(mid - 30, r.top() + 2, 60, 14), Qt::AlignCenter, QString::number(number));
                ++number;
            }
        }
    }
    painter.restore();
}

// Envelope, droppers (slack ones highlighted), then the wires over them.
void ElevationView::paintWires(QPainter& painter, const QSize& size, int frame) const {
    const Scene& s = *m_scene;
    if (const DynamicResult* d = s.dynamics()) {
        painter.setPen(QPen(kEnvelope, 1.0, Qt::DashLine));
        for (const WireEnvelope& e : d->envelopes) {
            const int w = s.mesh->findWire(e.wire);
            if (w < 0 || s.mesh->wires[static_cast<std::size_t>(w)].nodes.size() != e.x.size()) {
                continue;
            }
            const std::vector<int>& nodes = s.mesh->wires[static_cast<std::size_t>(w)].nodes;
            for (const std::vector<double>* bound : {&e.maxUz, &e.minUz}) {
                QPolygonF line;
                for (std::size_t i = 0; i < nodes.size(); ++i) {
                    const double z = s.positions[static_cast<std::size_t>(nodes[i])].z() + m_exaggeration * (*bound)[i];
                    line << toPixel(e.x[i], z, size);
                }
                painter.drawPolyline(line);
            }
        }
    }
    const std::vector<int> slack = slackDroppers(frame);
    for (std::size_t i = 0; i < s.mesh->droppers.size(); ++i) {
        const MeshDropper& dropper = s.mesh->droppers[i];
        const bool isSlack = std::binary_search(slack.begin(), slack.end(), static_cast<int>(i));
        painter.setPen(QPen(isSlack ? kSlack : kDropper, isSlack ? 2.5 : 1.0));
        const Eigen::Vector3d& up = s.positions[static_cast<std::size_t>(dropper.upperNode)];
        const Eigen::Vector3d& low = s.positions[static_cast<std::size_t>(dropper.lowerNode)];
        painter.drawLine(toPixel(up.x(), drawnZ(dropper.upperNode, frame), size),
                         toPixel(low.x(), drawnZ(dropper.lowerNode, frame), size));
    }
    // the first contact wire under the others, so that a wire beside it shows through its dashes
    std::vector<int> order(s.mesh->wires.size());
    for (std::size_t w = 0; w < order.size(); ++w) {
        order[w] = static_cast<int>(w);
    }
    std::stable_sort(order.begin(), order.end(), [&s](int a, int b) {
        return s.contactIndex[static_cast<std::size_t>(a)] < s.contactIndex[static_cast<std::size_t>(b)];
    });
    for (int w : order) {
        painter.setPen(wirePen(w));
        QPolygonF line;
        for (int node : s.mesh->wires[static_cast<std::size_t>(w)].nodes) {
            line << toPixel(s.positions[static_cast<std::size_t>(node)].x(), drawnZ(node, frame), size);
        }
        painter.drawPolyline(line);
    }
}

// Each pantograph: a head of 0.3 m along the track (at least a few pixels) on a frame down to
// the bottom of the view, its name above; the contact point marked when in contact.
void ElevationView::paintPantographs(QPainter& painter, const QSize& size, int frame) const {
    for (int i = 0; i < pantographCount(); ++i) {
        double x = 0.0, z = 0.0;
        if (!pantographHead(i, frame, x, z)) {
            continue;
        }
        const QPointF head = toPixel(x, z, size);
        const double halfPx = std::max(5.0, 0.15 * plotRect(size).width() / (m_x1 - m_x0));
        const QRectF r = plotRect(size);
        painter.setPen(QPen(QColor(60, 60, 60), 2.0));
        painter.drawLine(head + QPointF(0, 4), QPointF(head.x() - halfPx, r.bottom()));
        painter.drawLine(head + QPointF(0, 4), QPointF(head.x() + halfPx, r.bottom()));
        painter.setPen(Qt::NoPen);
        painter.setBrush(kHead);
        painter.drawRect(QRectF(head.x() - halfPx, head.y(), 2.0 * halfPx, 5.0));
        const PantographAt at = pantographAt(*m_scene->dynamics(), i, frameTime(frame));
        if (at.force > 0.0) {
            painter.setBrush(Qt::black);
            painter.drawEllipse(head, 2.5, 2.5);
        }
        painter.setBrush(Qt::NoBrush);
        painter.setPen(kHead);
        // centred on the head, but kept inside the plot (a pantograph at the line's start or end)
        const QString name = QString::fromStdString(m_scene->dynamics()->pantographs[static_cast<std::size_t>(i)].name);
        const double w = painter.fontMetrics().horizontalAdvance(name) + 4.0;
        const double left = std::clamp(head.x() - 0.5 * w, r.left(), std::max(r.left(), r.right() - w));
        const QRectF label(left, head.y() + 6, w, 14);
        painter.fillRect(label, QColor(255, 255, 255, 210)); // readable over the wires
        painter.drawText(label, Qt::AlignCenter, name);
    }
}

std::vector<ElevationView::Key> ElevationView::legendKeys() const {
    std::vector<Key> keys;
    if (!m_scene) {
        return keys;
    }
    const auto has = [this](WireRole role) {
        return std::any_of(m_scene->mesh->wires.begin(), m_scene->mesh->wires.end(),
                           [role](const MeshWire& w) { return w.role == role; });
    };
    keys.push_back({tr("messenger"), kMessenger, Qt::SolidLine});
    if (has(WireRole::Auxiliary)) {
        keys.push_back({tr("auxiliary messenger"), kAuxiliary, Qt::SolidLine});
    }
    if (has(WireRole::Stitch)) {
        keys.push_back({tr("stitch wire"), kStitch, Qt::SolidLine});
    }
    const std::vector<QString>& names = m_scene->contactNames;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const ContactStyle& style = kContactStyles[i % std::size(kContactStyles)];
        keys.push_back({names.size() > 1 ? tr("contact wire %1").arg(names[i]) : tr("contact wire"), style.colour,
                        names.size() > 1 ? style.style : Qt::SolidLine});
    }
    keys.push_back({tr("slack dropper"), kSlack, Qt::SolidLine});
    if (m_scene->dynamics() && !m_scene->dynamics()->envelopes.empty()) {
        keys.push_back({tr("uplift envelope"), kEnvelope, Qt::DashLine});
    }
    return keys;
}

// The scale statement, the instant shown and the key of the colours above the plot.
void ElevationView::paintLegend(QPainter& painter, const QSize& size, int frame) const {
    const QRectF r = plotRect(size);
    QString text = tr("Elevation, displacements × %1 (bar in mm)").arg(m_exaggeration, 0, 'g', 4);
    if (frame >= 0 && frame < frameCount()) {
        text += QStringLiteral("   ") + frameCaption(*m_scene->result, frame);
        text += tr("   slack droppers: %1").arg(slackDroppers(frame).size());
    } else {
        text += tr("   static state");
    }
    painter.setPen(Qt::black);
    painter.drawText(QRectF(r.left(), 2, r.width(), 14), Qt::AlignLeft | Qt::AlignVCenter, text);
    const std::vector<Key> keys = legendKeys();
    const QFontMetrics metrics(painter.font());
    double px = r.right();
    for (auto it = keys.rbegin(); it != keys.rend(); ++it) {
        const double w = metrics.horizontalAdvance(it->name);
        px -= w;
        painter.setPen(Qt::black);
        painter.drawText(QRectF(px, 16, w + 2, 14), Qt::AlignLeft | Qt::AlignVCenter, it->name);
        px -= 22;
        painter.setPen(QPen(it->colour, 2.0, it->style));
        painter.drawLine(QPointF(px, 23), QPointF(px + 18, 23));
        px -= 12;
    }
}

// A vertical bar of scaleBarMm at the plot's bottom right, on white, "50 mm" and the factor.
void ElevationView::paintScaleBar(QPainter& painter, const QSize& size) const {
    const double mm = scaleBarMm(size);
    if (mm <= 0.0) {
        return;
    }
    const QRectF r = plotRect(size);
    const double length = mm * pixelsPerMm(size);
    const QString label = tr("%1 mm").arg(mm, 0, 'g', 4);
    const QString factor = tr("displacement × %1").arg(m_exaggeration, 0, 'g', 4);
    const QFontMetrics metrics(painter.font());
    const double textW = std::max(metrics.horizontalAdvance(label), metrics.horizontalAdvance(factor)) + 6.0;
    const double height = std::max(length, 30.0) + 10.0; // room for the two lines of text
    const QRectF box(r.right() - textW - 22.0, r.bottom() - height - 4.0, textW + 18.0, height);
    painter.save();
    painter.setPen(QPen(QColor(180, 180, 180), 1.0));
    painter.setBrush(QColor(255, 255, 255, 230));
    painter.drawRect(box);
    const double bx = box.right() - 8.0, bottom = box.center().y() + 0.5 * length, top = bottom - length;
    painter.setPen(QPen(kScale, 2.0));
    painter.drawLine(QPointF(bx, top), QPointF(bx, bottom));
    painter.drawLine(QPointF(bx - 4.0, top), QPointF(bx + 4.0, top));
    painter.drawLine(QPointF(bx - 4.0, bottom), QPointF(bx + 4.0, bottom));
    const double mid = box.center().y();
    painter.drawText(QRectF(box.left() + 2.0, mid - 15.0, textW, 14.0), Qt::AlignRight | Qt::AlignVCenter, label);
    painter.drawText(QRectF(box.left() + 2.0, mid + 1.0, textW, 14.0), Qt::AlignRight | Qt::AlignVCenter, factor);
    painter.restore();
}

void ElevationView::wheelEvent(QWheelEvent* event) {
    if (!m_scene) {
        return;
    }
    const double factor = event->angleDelta().y() > 0 ? 0.8 : 1.25;
    const double x = xAtPixel(event->position().x(), size());
    const double width = std::clamp((m_x1 - m_x0) * factor, 2.0, 2.0 * (m_scene->xMax - m_scene->xMin) + 10.0);
    const double share = (x - m_x0) / (m_x1 - m_x0);
    m_follow = false;
    setXRange(x - share * width, x - share * width + width);
    event->accept();
}

void ElevationView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        m_dragging = true;
        m_dragged = false;
        m_pressPos = event->position();
        m_pressX0 = m_x0;
        m_pressX1 = m_x1;
    }
}

void ElevationView::mouseMoveEvent(QMouseEvent* event) {
    if (!m_dragging) {
        return;
    }
    const double dxPx = event->position().x() - m_pressPos.x();
    if (std::abs(dxPx) > 3.0) {
        m_dragged = true;
    }
    if (m_dragged) {
        const double dx = dxPx / plotRect(size()).width() * (m_pressX1 - m_pressX0);
        m_follow = false;
        setXRange(m_pressX0 - dx, m_pressX1 - dx);
    }
}

void ElevationView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !m_dragging) {
        return;
    }
    m_dragging = false;
    if (!m_dragged && m_scene && plotRect(size()).contains(event->position())) {
        Q_EMIT positionClicked(xAtPixel(event->position().x(), size()));
    }
}

void ElevationView::mouseDoubleClickEvent(QMouseEvent*) { showWholeLine(); }

} // namespace catenary::ui
