#pragma once
// The scene: the gallery of lessons, the field as typed expressions (with the error under the
// offending line; the last valid field stays in use), a slider for every parameter, the field's
// Jacobian, and the view. A preset field can be switched to its typed formula; a typed field's
// title, description, variables, parameters and time span are edited here too.

#include "fieldlab/scene.h"

#include <QWidget>

#include <map>
#include <utility>

class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QTimer;
class QVBoxLayout;

namespace fieldlab {

class JacobianView;
class ViewRangeEditor;

class ScenePanel : public QWidget {
    Q_OBJECT

public:
    /// A typed expression is applied once typing has paused this long (or at Enter), ms.
    static constexpr int kTypingPauseMs = 400;

    explicit ScenePanel(QWidget *parent = nullptr);

    /// The gallery entries: titles, resource paths and thumbnails.
    void setGallery(const QStringList &titles, const QStringList &paths, const QList<QPixmap> &thumbnails);
    /// Shows the scene's field and parameters for editing.
    void showScene(const Scene &scene);
    /// Another scene: the sliders' ranges chosen for this one no longer apply.
    void forgetSliderRanges() { m_ranges.clear(); }
    QListWidget *gallery() const { return m_gallery; }
    /// The editor line of component i of a typed field (tests type into it).
    QLineEdit *componentEditor(int i) const;
    /// The error shown under the expressions ("" when the field is valid).
    QString fieldError() const;
    /// Says why an edit of the field was refused, under the expressions.
    void showFieldError(const QString &message);
    /// Applies the typed expressions now, as Enter does, instead of after the pause.
    void commitExpressions();
    /// Typed text not yet applied (the pause has not ended).
    bool hasPendingExpressions() const { return m_pending; }
    /// Shows the view (ranges, drawn components named by variables, log axes) without emitting.
    void showView(const ViewDef &view, const QStringList &variables);
    ViewRangeEditor *viewEditor() const { return m_view; }
    JacobianView *jacobianView() const { return m_jacobian; }

signals:
    void galleryActivated(const QString &path);
    /// A typed field that parsed, or a parameter's value: the new definition.
    void fieldEdited(const fieldlab::FieldDef &field);
    /// The view typed or chosen in the panel (already checked).
    void viewEdited(const fieldlab::ViewDef &view);
    /// "Type This Field": replace the preset by its formula as a typed field.
    void typeFieldRequested();
    void titleEdited(const QString &title);
    void descriptionEdited(const QString &description);
    void timeSpanEdited(double t0, double t1);
    void variableAddRequested();
    void variableRemoveRequested(int component);
    void parameterAddRequested(const QString &name, double value);
    void parameterRemoveRequested(const QString &name);

private:
    void rebuildParameters(const Scene &scene);
    /// The slider's range of a parameter: the one chosen in the panel, or a span around value.
    std::pair<double, double> sliderRange(const std::string &name, double value) const;
    void buildHeader(QVBoxLayout *layout);
    void showHeader(const Scene &scene);
    void showExpressions(const ExpressionDef &expression);

    QListWidget *m_gallery;
    QLabel *m_description;
    QWidget *m_header;
    QLineEdit *m_title;
    QPlainTextEdit *m_descriptionEdit;
    QDoubleSpinBox *m_t0, *m_t1;
    std::pair<double, double> m_span; ///< the scene's t0 and t1 as shown
    QWidget *m_expressionBox;
    QVBoxLayout *m_expressionLayout;
    std::vector<QLineEdit *> m_components;
    QLabel *m_error;
    QWidget *m_parameterBox;
    QFormLayout *m_parameterLayout;
    QWidget *m_newParameter;
    QLineEdit *m_newParameterName;
    JacobianView *m_jacobian;
    ViewRangeEditor *m_view;
    QTimer *m_typingPause;
    bool m_pending = false;
    FieldDef m_field;
    std::map<std::string, std::pair<double, double>> m_ranges; ///< slider ranges chosen, by parameter
};

} // namespace fieldlab
