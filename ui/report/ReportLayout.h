#pragma once
// The page layout of the PDF report: one text document laid out for the PDF writer itself (its
// resolution and font metrics, so that the text is measured as it is painted), the figures as
// objects in the text flow (drawn as vectors by their chart), headings, table captions and
// figures kept on the page of what follows them, the header rows of a table repeated after a page
// break (Qt's pagination of <thead>), and a header and "Page N of M" on every page. Used by
// ReportPages.

#include <QObject>
#include <QString>
#include <QTextObjectInterface>
#include <vector>

class QPdfWriter;
class QTextDocument;

namespace catenary::ui::report {

struct Figure;

// The placeholder paragraph of figure `index` in the report's HTML, replaced by the figure.
QString figureSlot(std::size_t index);

// Draws the figures of a document (QTextObjectInterface); lives as long as the document's layout.
class FigureObjects : public QObject, public QTextObjectInterface {
    Q_OBJECT
    Q_INTERFACES(QTextObjectInterface)
public:
    explicit FigureObjects(std::vector<Figure>& figures, QObject* parent = nullptr)
        : QObject(parent), m_figures(figures) {}
    QSizeF intrinsicSize(QTextDocument* document, int position, const QTextFormat& format) override;
    void drawObject(QPainter* painter, const QRectF& rect, QTextDocument* document, int position,
                    const QTextFormat& format) override;

private:
    std::vector<Figure>& m_figures;
};

// Lays `document` out for the body of the pages of `writer` (A4, 20 mm margins), with the figure
// slots replaced by `figures` (drawn by `objects`), then paints every page with `header` on top.
void paintDocument(QPdfWriter& writer, QTextDocument& document, std::vector<Figure>& figures,
                   FigureObjects& objects, const QString& header);

} // namespace catenary::ui::report
