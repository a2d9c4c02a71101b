#pragma once
// Models built in memory for tests (no JSON), with the seed paper's data where it exists.

#include "model/Model.h"

namespace catenary::test {

// One wire, one span, fixed ends: the seed's model-problem wire (Table 1) by default.
inline Model singleWire(double length = 50.0, double tension = 20000.0, double massPerLength = 1.0,
                        double ea = 1.5e7, double gravity = 0.0, double h = 0.25) {
    Model m;
    m.name = "single wire";
    m.gravity = gravity;
    SectionSpec s;
    s.name = "S";
    s.spanLengths = {length};
    s.encumbrance = 0.0;
    WireSpec w;
    w.name = "W";
    w.role = WireRole::Contact;
    w.tension = tension;
    w.massPerLength = massPerLength;
    w.axialStiffness = ea;
    s.wires.push_back(w);
    m.sections.push_back(s);
    m.discretization.maxElementLength = h;
    m.dynamics.integrator = generalizedAlphaIntegrator(0.1);
    m.dynamics.timeStep = 1e-3;
    m.dynamics.duration = 0.1;
    m.dynamics.outputRate = 1000.0;
    return m;
}

// A simple catenary (messenger + contact wire) with `spans` spans of `length` m, droppers at
// the given positions in every span, spring supports at intermediate supports.
inline Model simpleCatenary(int spans = 3, double length = 50.0, double presag = 0.0,
                            std::vector<double> droppers = {5.0, 12.5, 20.0, 25.0, 30.0, 37.5, 45.0}) {
    Model m;
    m.name = "simple catenary";
    m.gravity = 9.81;
    SectionSpec s;
    s.name = "S";
    s.spanLengths.assign(static_cast<std::size_t>(spans), length);
    s.contactHeight = 5.3;
    s.encumbrance = 1.2;
    WireSpec mw;
    mw.name = "MW";
    mw.role = WireRole::Messenger;
    mw.tension = 16000.0;
    mw.massPerLength = 1.07;
    mw.axialStiffness = 1.16e7;
    WireSpec cw;
    cw.name = "CW";
    cw.role = WireRole::Contact;
    cw.tension = 20000.0;
    cw.massPerLength = 1.35;
    cw.axialStiffness = 1.5e7;
    cw.presag = presag;
    s.wires = {mw, cw};
    DropperSpec d;
    d.upperWire = "MW";
    d.lowerWire = "CW";
    d.positions = std::move(droppers);
    d.massPerLength = 0.117;
    d.axialStiffness = 2.0e5;
    d.clampMassUpper = 0.195;
    d.clampMassLower = 0.165;
    s.droppers.push_back(d);
    SupportSpec mwSupport;
    mwSupport.kind = SupportKind::Spring;
    mwSupport.stiffness = 50000.0;
    SupportSpec cwSupport;
    cwSupport.kind = SupportKind::Spring;
    cwSupport.stiffness = 300.0;
    s.supports = {{"MW", mwSupport}, {"CW", cwSupport}};
    m.sections.push_back(s);
    m.discretization.maxElementLength = 0.5;
    m.dynamics.integrator = newmarkIntegrator(0.3025, 0.6);
    m.dynamics.timeStep = 1e-3;
    m.dynamics.duration = 0.5;
    return m;
}

} // namespace catenary::test

namespace catenary::test {

// The EN 50318:2002 two-mass pantograph: head 7.2 kg on 4200 N/m, 10 N s/m; frame 15 kg on
// 50 N/m, 90 N s/m to the roof; static force 120 N.
inline PantographModel twoMassPantograph(double staticForce = 120.0) {
    PantographModel p;
    p.name = "two-mass";
    p.stages = {{7.2, 4200.0, 10.0, 0.0, 0.0}, {15.0, 50.0, 90.0, 0.0, 0.0}};
    p.staticForce = staticForce;
    return p;
}

inline void addTrain(Model& m, const PantographModel& p, double speed, double start,
                     std::vector<double> offsets = {0.0}) {
    m.pantographModels.push_back(p);
    m.train.speed = speed;
    m.train.start = start;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        m.train.pantographs.push_back({"P" + std::to_string(i + 1), p.name, offsets[i]});
    }
}

} // namespace catenary::test
