#include "ReportLayout.h"

#include "ReportPages.h"

#include <QAbstractTextDocumentLayout>
#include <QCoreApplication>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFrame>
#include <QTextLayout>
#include <QTextTable>
#include <cmath>

namespace catenary::ui::report {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ReportWriter", text);
}

constexpr double kMarginMm = 20.0; // all four sides; the header and footer lie in the margins
constexpr int kFigureType = QTextFormat::UserObject + 1;
constexpr int kFigureIndex = QTextFormat::UserProperty + 1;
constexpr int kFigureWidth = QTextFormat::UserProperty + 2; // device pixels of the writer
constexpr int kFigureHeight = QTextFormat::UserProperty + 3;
constexpr int kKeepWithNext = QTextFormat::UserProperty + 4; // a block format's: on the page of what follows
constexpr double kSlack = 1.0;                               // device pixels (1/1200 in)
constexpr double kImageHeightShare = 0.45;                   // of the body's height, at most, for a picture

struct PageGeometry {
    QRectF body;         // device pixels
    double margin = 0.0; // device pixels
    QSizeF page;
};

PageGeometry geometryOf(QPdfWriter& writer) {
    PageGeometry g;
    g.page = QSizeF(writer.width(), writer.height());
    g.margin = kMarginMm / 25.4 * writer.resolution();
    g.body = QRectF(g.margin, g.margin, g.page.width() - 2 * g.margin, g.page.height() - 2 * g.margin);
    return g;
}

QSizeF figureSize(const Figure& figure, const QSizeF& body) {
    if (figure.chart) {
        return QSizeF(body.width(), body.width() * figure.layoutSize.height() / figure.layoutSize.width());
    }
    return QSizeF(figure.image.size())
        .scaled(body.width(), kImageHeightShare * body.height(), Qt::KeepAspectRatio);
}

// Replaces each figure slot paragraph by its figure, centred, kept with its caption.
void insertFigures(QTextDocument& document, const std::vector<Figure>& figures, const QSizeF& body) {
    const QRegularExpression slot(QStringLiteral("^@@figure (\\d+)@@$"));
    for (QTextBlock block = document.begin(); block.isValid(); block = block.next()) {
        const QRegularExpressionMatch match = slot.match(block.text());
        const std::size_t index = match.hasMatch() ? match.captured(1).toULong() : figures.size();
        if (index >= figures.size()) {
            continue;
        }
        const QSizeF size = figureSize(figures[index], body);
        QTextCharFormat object;
        object.setObjectType(kFigureType);
        object.setProperty(kFigureIndex, static_cast<int>(index));
        object.setProperty(kFigureWidth, size.width());
        object.setProperty(kFigureHeight, size.height());
        QTextCursor cursor(block);
        cursor.movePosition(QTextCursor::EndOfBlock, QTextCursor::KeepAnchor);
        cursor.insertText(QString(QChar::ObjectReplacementCharacter), object);
        QTextBlockFormat format = block.blockFormat();
        format.setAlignment(Qt::AlignHCenter);
        format.setProperty(kKeepWithNext, true);
        cursor.setBlockFormat(format);
    }
}

// A word joiner after every "/" inside a word: Qt may break a line there ("kg/" "m").
void joinAtSlashes(QTextDocument& document) {
    const QString joiner(QChar(0x2060)); // invisible, not in the text pdftotext reads
    for (QTextCursor cursor = document.find(QStringLiteral("/")); !cursor.isNull();
         cursor = document.find(QStringLiteral("/"), cursor)) {
        const QChar next = document.characterAt(cursor.position());
        if (!next.isSpace() && next != QChar::ParagraphSeparator && next != joiner.front()) {
            cursor.clearSelection();
            cursor.insertText(joiner);
        }
    }
}

// A block or a table of the top level of the document, where it starts on the pages.
struct FlowItem {
    QTextBlock block; // invalid for a table
    QTextTable* table = nullptr;
    double top = 0.0;        // its first line, or the table's top
    double contentTop = 0.0; // its first line, or the table's first row below its header rows
    bool keep = false;       // to be on the page of the next item
    bool empty = false;      // a block without text (Qt puts one after each table)
};

double blockLineTop(const QTextDocument& document, const QTextBlock& block) {
    const QRectF rect = document.documentLayout()->blockBoundingRect(block);
    const QTextLayout* layout = block.layout();
    return layout && layout->lineCount() > 0 ? rect.top() + layout->lineAt(0).y() : rect.top();
}

std::vector<FlowItem> flowItems(const QTextDocument& document) {
    std::vector<FlowItem> items;
    for (auto it = document.rootFrame()->begin(); !it.atEnd(); ++it) {
        FlowItem item;
        if (auto* table = qobject_cast<QTextTable*>(it.currentFrame())) {
            item.table = table;
            item.top = document.documentLayout()->frameBoundingRect(table).top();
            const int row = std::min(table->format().headerRowCount(), table->rows() - 1);
            item.contentTop =
                row >= 0 ? blockLineTop(document, table->cellAt(row, 0).firstCursorPosition().block())
                         : item.top;
        } else if (it.currentBlock().isValid()) {
            item.block = it.currentBlock();
            item.top = item.contentTop = blockLineTop(document, item.block);
            const QTextBlockFormat format = item.block.blockFormat();
            item.keep = format.headingLevel() > 0 || format.boolProperty(kKeepWithNext);
            item.empty = item.block.text().isEmpty();
        } else {
            continue;
        }
        items.push_back(item);
    }
    return items;
}

void breakBefore(const FlowItem& item) {
    QTextCursor cursor(item.block);
    QTextBlockFormat format = item.block.blockFormat();
    format.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
    cursor.setBlockFormat(format);
}

// One page break before a heading, caption or figure that would end a page without what follows
// it; false when there is none left to add.
bool keepOneWithNext(QTextDocument& document, double pageHeight) {
    const std::vector<FlowItem> items = flowItems(document);
    // a line moved to the next page starts at its top, give or take rounding: a pixel of slack
    const auto page = [pageHeight](double y) { return std::floor((y + kSlack) / pageHeight); };
    for (std::size_t i = 0; i + 1 < items.size(); ++i) {
        if (!items[i].keep) {
            continue;
        }
        std::size_t next = i + 1;
        while (next + 1 < items.size() && items[next].empty) {
            ++next;
        }
        std::size_t start = i; // the first of a run of kept items (a heading, then a caption)
        while (start > 0 && items[start - 1].keep && page(items[start - 1].top) == page(items[i].top)) {
            --start;
        }
        const double atTop = items[start].top - page(items[start].top) * pageHeight;
        if (page(items[i].top) != page(items[next].contentTop) && atTop > 0.02 * pageHeight) {
            breakBefore(items[start]);
            return true;
        }
    }
    return false;
}

class PagePainter {
public:
    PagePainter(QPdfWriter& writer, int pages, QString header)
        : m_writer(writer), m_geometry(geometryOf(writer)), m_pages(pages), m_header(std::move(header)) {
        m_painter.begin(&writer);
    }

    void drawDocument(QTextDocument& document) {
        const QRectF& b = m_geometry.body;
        const double h = document.pageSize().height();
        for (int p = 0; p < document.pageCount(); ++p) {
            newPage();
            m_painter.save();
            m_painter.translate(b.left(), b.top() - p * h);
            // a pixel short: a line that starts at the page's end, give or take rounding, is the
            // next page's (drawn, clipped, on both its text would be there twice)
            document.drawContents(&m_painter, QRectF(0, p * h, b.width(), h - kSlack));
            m_painter.restore();
        }
        m_painter.end();
    }

private:
    void newPage() {
        if (m_page > 0) {
            m_writer.newPage();
        }
        ++m_page;
        QFont font(QStringLiteral("sans-serif"));
        font.setPointSizeF(8);
        m_painter.setFont(font);
        m_painter.setPen(QColor(80, 80, 80));
        const QRectF& b = m_geometry.body;
        const double gap = 0.35 * m_geometry.margin;
        m_painter.drawText(QRectF(b.left(), 0, b.width(), m_geometry.margin - gap),
                           Qt::AlignLeft | Qt::AlignBottom, m_header);
        m_painter.drawLine(QPointF(b.left(), m_geometry.margin - 0.7 * gap),
                           QPointF(b.right(), m_geometry.margin - 0.7 * gap));
        m_painter.drawText(QRectF(b.left(), b.bottom() + gap, b.width(), m_geometry.margin - gap),
                           Qt::AlignRight | Qt::AlignTop, tr("Page %1 of %2").arg(m_page).arg(m_pages));
        m_painter.setPen(Qt::black);
    }

    QPdfWriter& m_writer;
    PageGeometry m_geometry;
    QPainter m_painter;
    int m_page = 0;
    int m_pages = 0;
    QString m_header;
};

} // namespace

QString figureSlot(std::size_t index) {
    return QStringLiteral("@@figure %1@@").arg(index);
}

QSizeF FigureObjects::intrinsicSize(QTextDocument*, int, const QTextFormat& format) {
    return QSizeF(format.doubleProperty(kFigureWidth), format.doubleProperty(kFigureHeight));
}

void FigureObjects::drawObject(QPainter* painter, const QRectF& rect, QTextDocument*, int,
                               const QTextFormat& format) {
    const int index = format.intProperty(kFigureIndex);
    if (index < 0 || index >= static_cast<int>(m_figures.size())) {
        return;
    }
    Figure& figure = m_figures[static_cast<std::size_t>(index)];
    painter->save();
    if (figure.chart) {
        figure.chart->renderInto(*painter, rect, figure.layoutSize);
    } else {
        painter->drawImage(rect, figure.image);
    }
    painter->restore();
}

void paintDocument(QPdfWriter& writer, QTextDocument& document, std::vector<Figure>& figures,
                   FigureObjects& objects, const QString& header) {
    const PageGeometry geometry = geometryOf(writer);
    document.documentLayout()->setPaintDevice(&writer); // measured with the device it is painted on
    document.setUseDesignMetrics(true);
    QTextOption option = document.defaultTextOption();
    option.setWrapMode(QTextOption::WordWrap); // never inside a word
    document.setDefaultTextOption(option);
    document.setDocumentMargin(0.0);
    document.documentLayout()->registerHandler(kFigureType, &objects);
    insertFigures(document, figures, geometry.body.size());
    joinAtSlashes(document);
    document.setPageSize(geometry.body.size());
    for (int added = 0; added < 200 && keepOneWithNext(document, geometry.body.height()); ++added) {
    }
    PagePainter painter(writer, document.pageCount(), header);
    painter.drawDocument(document);
}

} // namespace catenary::ui::report
