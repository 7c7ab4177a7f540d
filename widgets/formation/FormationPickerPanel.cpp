#include "widgets/formation/FormationPickerPanel.h"

#include "ai/formation/FormationSetup.h"
#include "ai/formation/FormationSolver.h"
#include "ai/formation/FormationTemplateFile.h"
#include "ai/formation/HungarianAssignment.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <chrono>

namespace ssl::widgets {

using namespace ssl::ai;

namespace {
enum Column { ColMethod, ColTotal, ColMax, ColSpacing, ColTime, ColToFormation, ColCount };

} // namespace

FormationPickerPanel::FormationPickerPanel(QWidget *parent) : QWidget(parent)
{
    qRegisterMetaType<std::vector<ssl::ai::FormationRobot>>();
    qRegisterMetaType<std::vector<ssl::ai::FormationPreview>>();
    qRegisterMetaType<ssl::ai::FormationIntent>();

    auto *robotsBox = new QGroupBox(tr("Robots"));
    m_robotList = new QListWidget;
    auto *rl = new QVBoxLayout(robotsBox);
    rl->addWidget(m_robotList);

    auto *shapeBox = new QGroupBox(tr("Shape and constraints"));
    m_shape = new QComboBox;
    // Items carry their FormationKind: nothing reads the shape from an index.
    m_shape->addItem(tr("Line"), static_cast<int>(FormationKind::Line));
    m_shape->addItem(tr("Circle"), static_cast<int>(FormationKind::Circle));
    m_shape->addItem(tr("Template file"), static_cast<int>(FormationKind::Template));
    m_shape->addItem(tr("Custom (field view)"), static_cast<int>(FormationKind::Custom));
    m_templateLabel = new QLabel(tr("no template"));
    m_loadTemplate = new QPushButton(tr("Load template…"));
    m_minSpacing = new QDoubleSpinBox;
    m_minSpacing->setRange(0.0, 5.0);
    m_minSpacing->setDecimals(3);
    m_minSpacing->setSingleStep(0.01);
    m_minSpacing->setSuffix(QStringLiteral(" m"));
    m_minSpacing->setValue(FormationRequest::kDefaultMinSpacing_m);
    m_maxSpeed = new QDoubleSpinBox;
    m_maxSpeed->setRange(0.1, 6.0);
    m_maxSpeed->setSuffix(QStringLiteral(" m/s"));
    m_maxSpeed->setValue(m_limits.maxSpeed);
    m_maxAcceleration = new QDoubleSpinBox;
    m_maxAcceleration->setRange(0.1, 20.0);
    m_maxAcceleration->setSuffix(QStringLiteral(" m/s²"));
    m_maxAcceleration->setValue(m_limits.maxAcceleration);
    auto *form = new QFormLayout(shapeBox);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // a narrow dock: fields under their labels
    form->addRow(tr("Shape"), m_shape);
    auto *templateRow = new QHBoxLayout;
    templateRow->addWidget(m_templateLabel, 1);
    templateRow->addWidget(m_loadTemplate);
    form->addRow(tr("Template"), templateRow);
    form->addRow(tr("Min spacing"), m_minSpacing);
    form->addRow(tr("Max speed"), m_maxSpeed);
    form->addRow(tr("Max acceleration"), m_maxAcceleration);

    auto *methodsBox = new QGroupBox(tr("Methods to compare"));
    m_methodBox = methodsBox;
    new QVBoxLayout(methodsBox);

    m_table = new QTableWidget(0, ColCount);
    m_table->setHorizontalHeaderLabels({tr("method"), tr("total m"), tr("max m"), tr("min gap m"), tr("solve ms"),
                                        tr("to formation s")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);

    m_chosen = new QComboBox;
    m_execute = new QPushButton(tr("Execute"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_status = new QLabel;
    m_status->setWordWrap(true);
    // Method, then its buttons, on two rows: the panel fits a dock beside a
    // field that keeps half the window.
    auto *actions = new QVBoxLayout;
    auto *method = new QHBoxLayout;
    method->addWidget(new QLabel(tr("Method")));
    method->addWidget(m_chosen, 1);
    auto *buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(m_execute);
    buttons->addWidget(m_cancel);
    actions->addLayout(method);
    actions->addLayout(buttons);

    auto *left = new QVBoxLayout;
    left->addWidget(robotsBox, 1);
    left->addWidget(shapeBox);
    left->addWidget(methodsBox);
    auto *right = new QVBoxLayout;
    right->addWidget(m_table, 1);
    right->addLayout(actions);
    right->addWidget(m_status);
    auto *top = new QHBoxLayout(this);
    top->addLayout(left, 2);
    top->addLayout(right, 3);

    connect(m_robotList, &QListWidget::itemChanged, this, [this] {
        if (!m_updating)
            recompute();
    });
    connect(m_shape, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        rebuildMethods();
        recompute();
    });
    connect(m_loadTemplate, &QPushButton::clicked, this, &FormationPickerPanel::loadTemplateDialog);
    for (QDoubleSpinBox *s : {m_minSpacing, m_maxSpeed, m_maxAcceleration})
        connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { recompute(); });
    connect(m_table, &QTableWidget::cellClicked, this, [this](int row, int) {
        if (QTableWidgetItem *item = m_table->item(row, ColMethod))
            setChosenMethod(item->text());
    });
    connect(m_execute, &QPushButton::clicked, this, &FormationPickerPanel::execute);
    connect(m_cancel, &QPushButton::clicked, this, &FormationPickerPanel::cancel);
    rebuildMethods();
    recompute();
}

void FormationPickerPanel::setRobots(const std::vector<ssl::ai::FormationRobot> &robots)
{
    const std::vector<int> keep = selectedRobots();
    m_robots = robots;
    rebuildRobotList();
    if (!keep.empty())
        setSelectedRobots(keep); // recomputes
    else
        recompute();
}

void FormationPickerPanel::rebuildRobotList()
{
    m_updating = true;
    m_robotList->clear();
    for (const auto &r : m_robots) {
        auto *item = new QListWidgetItem(QStringLiteral("robot %1  (%2, %3) m")
                                             .arg(r.id)
                                             .arg(r.position_m.x(), 0, 'f', 2)
                                             .arg(r.position_m.y(), 0, 'f', 2));
        item->setData(Qt::UserRole, r.id);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(Qt::Checked);
        m_robotList->addItem(item);
    }
    m_updating = false;
}

void FormationPickerPanel::setSelectedRobots(const std::vector<int> &ids)
{
    m_updating = true;
    for (int i = 0; i < m_robotList->count(); ++i) {
        QListWidgetItem *item = m_robotList->item(i);
        const bool on = std::find(ids.begin(), ids.end(), item->data(Qt::UserRole).toInt()) != ids.end();
        item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
    m_updating = false;
    recompute();
}

std::vector<int> FormationPickerPanel::selectedRobots() const
{
    std::vector<int> ids;
    for (int i = 0; i < m_robotList->count(); ++i)
        if (m_robotList->item(i)->checkState() == Qt::Checked)
            ids.push_back(m_robotList->item(i)->data(Qt::UserRole).toInt());
    return ids;
}

void FormationPickerPanel::setShape(Shape shape) { m_shape->setCurrentIndex(m_shape->findData(static_cast<int>(shape))); }

FormationPickerPanel::Shape FormationPickerPanel::shape() const { return static_cast<Shape>(m_shape->currentData().toInt()); }

bool FormationPickerPanel::loadTemplate(const QString &path)
{
    const QString resolved = QFileInfo::exists(path) ? path : FormationTemplateFile::builtInPath(path);
    const FormationTemplateLoad load = FormationTemplateFile::load(resolved);
    if (!load.formation) {
        showStatus(load.error, true);
        return false;
    }
    m_templatePoints = load.formation->points;
    m_templateScaling = load.formation->scaling;
    m_templateName = load.formation->name;
    m_templateLabel->setText(QStringLiteral("%1 (%2 points%3)")
                                 .arg(m_templateName)
                                 .arg(m_templatePoints.size())
                                 .arg(m_templateScaling ? tr(", scalable") : QString()));
    if (shape() != Shape::Template)
        setShape(Shape::Template); // recomputes
    else
        recompute();
    return true;
}

void FormationPickerPanel::loadTemplateDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Formation template"), {}, tr("Templates (*.json)"));
    if (!path.isEmpty())
        loadTemplate(path);
}

void FormationPickerPanel::setCustomPoints(const ai::Points2 &points_m)
{
    m_customPoints = points_m;
    if (shape() == Shape::Custom)
        recompute();
}

void FormationPickerPanel::setMinSpacing(double metres) { m_minSpacing->setValue(metres); }

QStringList FormationPickerPanel::methodNames() const
{
    QStringList names;
    for (const auto &m : FormationSetup::methods(shape()))
        names << QString::fromStdString(m);
    return names;
}

void FormationPickerPanel::rebuildMethods()
{
    for (QCheckBox *c : m_methodChecks)
        delete c;
    m_methodChecks.clear();
    const QString chosen = m_chosen->currentText();
    m_chosen->clear();
    for (const QString &m : methodNames()) {
        auto *c = new QCheckBox(m);
        c->setChecked(true);
        connect(c, &QCheckBox::toggled, this, [this] { recompute(); });
        m_methodBox->layout()->addWidget(c);
        m_methodChecks.push_back(c);
        m_chosen->addItem(m);
    }
    const int keep = m_chosen->findText(chosen.isEmpty() ? QStringLiteral("optimal_spaced") : chosen);
    m_chosen->setCurrentIndex(keep >= 0 ? keep : m_chosen->findText(QStringLiteral("optimal_spaced")));
}

void FormationPickerPanel::setMethodChecked(const QString &method, bool checked)
{
    for (QCheckBox *c : m_methodChecks)
        if (c->text() == method)
            c->setChecked(checked);
}

void FormationPickerPanel::setChosenMethod(const QString &method)
{
    const int i = m_chosen->findText(method);
    if (i >= 0)
        m_chosen->setCurrentIndex(i);
}

QString FormationPickerPanel::chosenMethod() const { return m_chosen->currentText(); }

QString FormationPickerPanel::statusText() const { return m_status->text(); }

void FormationPickerPanel::showStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
}

FormationIntent FormationPickerPanel::currentIntent(const std::string &method) const
{
    FormationIntent intent;
    for (const int id : selectedRobots())
        for (const auto &r : m_robots)
            if (r.id == id)
                intent.robots.push_back({m_team, id});
    intent.kind = shape();
    intent.method = method;
    intent.minSpacing_m = m_minSpacing->value();
    intent.templatePoints = m_templatePoints;
    intent.templateScaling = m_templateScaling;
    intent.customPoints = m_customPoints;
    intent.limits.maxSpeed = m_maxSpeed->value();
    intent.limits.maxAcceleration = m_maxAcceleration->value();
    return intent;
}

void FormationPickerPanel::recompute()
{
    m_previews.clear();
    m_table->setRowCount(0);
    // The live preview from the positions the panel was given; the engine
    // solves again from the tracked state when Execute sends the request.
    std::vector<int> ids;
    Points2 starts;
    for (const int id : selectedRobots())
        for (const auto &r : m_robots)
            if (r.id == id) {
                ids.push_back(id);
                starts.push_back(r.position_m);
            }
    QString problem;
    if (ids.empty())
        problem = tr("Select robots.");
    else if (shape() == Shape::Template && m_templatePoints.empty())
        problem = tr("Load a template file.");
    else if (shape() == Shape::Custom && m_customPoints.empty())
        problem = tr("Draw points on the field view.");
    for (QCheckBox *c : m_methodChecks) {
        if (!problem.isEmpty() || !c->isChecked())
            continue;
        m_previews.push_back(FormationSetup::preview(currentIntent(c->text().toStdString()), ids, starts));
    }
    for (const auto &p : m_previews) {
        const int row = m_table->rowCount();
        m_table->insertRow(row);
        const auto cell = [&](int col, const QString &text) {
            auto *item = new QTableWidgetItem(text);
            if (col != ColMethod)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(row, col, item);
            return item;
        };
        cell(ColMethod, QString::fromStdString(p.result.method));
        if (!p.result.ok()) {
            cell(ColTotal, QString::fromStdString(p.result.error))->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
            m_table->setSpan(row, ColTotal, 1, ColCount - ColTotal);
            continue;
        }
        cell(ColTotal, QString::number(p.result.totalDisplacement, 'f', 3));
        cell(ColMax, QString::number(p.result.maxDisplacement, 'f', 3));
        cell(ColSpacing, QString::number(p.result.minSpacing, 'f', 3));
        cell(ColTime, QString::number(p.result.time_us / 1000.0, 'f', 2));
        QTableWidgetItem *t = cell(ColToFormation, p.timeToFormation >= 0 ? QString::number(p.timeToFormation, 'f', 2)
                                                                           : tr("no safe plan"));
        if (p.timeToFormation < 0)
            t->setToolTip(QString::fromStdString(p.planError));
    }
    if (problem.isEmpty())
        showStatus(tr("%1 robots, %2 methods compared.").arg(ids.size()).arg(m_previews.size()), false);
    else
        showStatus(problem, false);
    Q_EMIT previewsChanged(m_previews);
}

void FormationPickerPanel::execute()
{
    const std::string method = chosenMethod().toStdString();
    const FormationPreview *chosen = nullptr;
    for (const auto &p : m_previews)
        if (p.result.method == method)
            chosen = &p;
    if (!chosen || !chosen->result.ok()) {
        showStatus(tr("Nothing to execute: method %1 has no result.").arg(chosenMethod()), true);
        return;
    }
    if (!chosen->plan.collisionFree) {
        showStatus(tr("Not executed: %1").arg(QString::fromStdString(chosen->planError)), true);
        return;
    }
    const FormationIntent intent = currentIntent(method);
    showStatus(tr("Executing %1: %2 robots, about %3 s to formation (planned again from the tracked positions).")
                   .arg(chosenMethod())
                   .arg(intent.robots.size())
                   .arg(chosen->timeToFormation, 0, 'f', 2),
               false);
    Q_EMIT executeRequested(intent);
}

void FormationPickerPanel::cancel()
{
    showStatus(tr("Cancelled."), false);
    Q_EMIT cancelRequested();
}

} // namespace ssl::widgets
