// froude vof: two incompressible immiscible phases with a sharp interface (OpenFOAM's interFoam
// cases, laminar or RAS): phase fraction by MULES, p_rgh, PIMPLE, time step from maxCo and maxAlphaCo.
#include <chrono>
#include <ctime>

#include "froude/core/io/run_context.hpp"
#include "froude/core/io/run_control.hpp"
#include "froude/core/io/time.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/output/wall_function_objects.hpp"
#include "froude/core/turbulence/wall_functions.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/force_function_objects.hpp"
#include "froude/core/output/function_objects.hpp"
#include "froude/core/parallel/parallel_run.hpp"
#include "froude/vof/bc/register_vof_bcs.hpp"
#include "froude/vof/interface_height.hpp"
#include "froude/vof/sources/register_vof_sources.hpp"
#include "froude/vof/two_phase_flow.hpp"
#include "froude/overset/overset_mesh.hpp"
#include "froude/ship/case_mesh_motion.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto run = froude::RunContext::from_command_line(argc, argv, "vof", "Two-phase incompressible flow with a sharp interface (interFoam cases).",
                                                         [](froude::CommandLine& cl) { froude::add_parallel_option(cl); });
        if (run.help_requested()) return 0;
        const froude::Communicator& comm = froude::start_parallel(run);
        froude::Case& cs = run.case_dir();
        froude::Log& log = run.log();
        const froude::Dict& control_dict = cs.dict("system/controlDict");
        const auto control = froude::RunControl::from_dict(control_dict);
        const double max_alpha_co = control_dict.get<double>("maxAlphaCo");
        log.set_precision(control.write_precision);
        const auto [t0, t0_name] = cs.start_time(control);
        froude::PolyMesh mesh = froude::read_poly_mesh(cs.time_root() / "constant" / "polyMesh");
        froude::Time time(control, t0);
        froude::FvContext fv(mesh, cs.dict("system/fvSchemes"), time, comm);
        // A moving mesh (constant/dynamicMeshDict): prescribed solid-body motion of zones, or zones following
        // rigid bodies (rigidBodyMotion, forces with the mixture's density); moved to the start time now.
        froude::ship::CaseMeshMotion motion(cs, mesh, fv, t0_name, t0, log, froude::ship::BodyMeshMotion::Density::field);
        froude::ship::BodyMeshMotion* bodies = motion.bodies();
        froude::BcRegistries bcs;
        froude::register_bcs(bcs);
        froude::register_vof_bcs(bcs);
        froude::register_turbulence_bcs(bcs);
        const froude::PimpleControl pimple(cs.dict("system/fvSolution"), mesh);
        if (pimple.mode() != froude::CouplingMode::pimple) {
            cs.dict("system/fvSolution").at(pimple.dict_name()).fail("the two-phase solver runs PIMPLE", "a PIMPLE dictionary");
        }
        log.line(pimple.banner());
        froude::SourceRegistry source_types = froude::core_source_registry();
        froude::vof::register_vof_sources(source_types);
        froude::FvSources sources({cs, fv, log}, source_types);
        // Overset (constant/dynamicMeshDict: dynamicOversetFvMesh): the cells' coupling before any equation.
        const auto overset = froude::overset::OversetMesh::from_case(cs, mesh, bcs, t0_name, log);
        if (overset && comm.parallel()) {
            // Donors are searched on this process's cells only: a decomposed overset case would be wrong.
            cs.dict("constant/dynamicMeshDict").at("dynamicFvMesh").fail("an overset mesh runs on one process only (for now)", "a serial run");
        }
        if (overset) overset->update(fv, log);
        froude::TwoPhaseFlow flow(cs, fv, pimple, bcs, sources, t0_name, log);
        if (overset) {
            flow.add_output(overset->cell_types());
            flow.add_output(*overset->zone_id());
        }
        if (flow.restore(t0_name, time)) log.line("Continuing exactly from froude/" + t0_name + ".h5 (full-precision state)");
        froude::FieldSet field_set{{&flow.p_rgh(), &flow.p(), &flow.alpha()}, {&flow.U()}};
        for (const froude::VolField<froude::scalar>* f : flow.turbulence().fields()) field_set.scalars.push_back(f);
        froude::FunctionObjects functions(control_dict, mesh, cs.root(), t0_name, field_set, comm);
        froude::add_wall_function_objects(functions, control_dict, flow.turbulence(), cs.root(), t0_name);
        froude::add_force_function_objects(functions, control_dict, flow.turbulence(), flow.p(), cs.root(), t0_name, &flow.rho());
        froude::vof::add_vof_function_objects(functions, control_dict, flow.alpha(), flow.gravity(), cs.root(), t0_name, comm);
        if (const std::string w = control.function_objects_warning(); !w.empty()) log.line(w);
        run.check_inputs();

        const int digits = log.precision();
        auto fmt = [&](double v) { return froude::format_scalar(v, digits); };
        const double volume0 = flow.phase_volume();
        const auto wall0 = std::chrono::steady_clock::now();
        // The first step shrinks to maxCo when the flow already moves (OpenFOAM's setInitialDeltaT).
        if (control.adjust_time_step && time.index() == 0) {
            if (const double co = flow.courant().max; co > 1e-15) {
                time.set_delta_t(std::min(control.max_co * time.delta_t() / co, std::min(time.delta_t(), control.max_delta_t)));
            }
        }
        log.line("\nStarting time loop\n");
        while (true) {
            const auto co = flow.courant();
            const auto aco = flow.interface_courant();
            log.line("Courant Number mean: " + fmt(co.mean) + " max: " + fmt(co.max));
            log.line("Interface Courant Number mean: " + fmt(aco.mean) + " max: " + fmt(aco.max));
            if (co.max > 1e3) {
                throw froude::NumericalError("Courant number " + froude::format_scalar(co.max, 6) + " at time " + time.name() +
                                             ": the solution diverges (the last written time is kept; reduce deltaT, maxCo or maxAlphaCo)");
            }
            if (control.adjust_time_step) {
                const double f = std::min(control.max_co / (co.max + 1e-15), max_alpha_co / (aco.max + 1e-15));
                time.set_delta_t(std::min(std::min(std::min(f, 1.0 + 0.1 * f), 1.2) * time.delta_t(), control.max_delta_t));
                log.line("deltaT = " + fmt(time.delta_t()));
            }
            if (!time.advance()) break;
            log.line("Time = " + time.name() + "\n");
            flow.start_step();
            if (motion.moving()) {
                // The mesh moves once per step, before the outer correctors (moveMeshOuterCorrectors no);
                // bodies first take the forces of the last step to the step's end.
                if (bodies) bodies->step(time.delta_t(), flow.turbulence(), flow.p(), &flow.rho());
                motion.move(time.value());
                const std::shared_ptr<const froude::CellCoupling> previous = overset ? overset->shared_coupling() : nullptr;
                if (overset) overset->update(fv, log);
                flow.mesh_moved(previous.get());
            }
            froude::PimpleLoop outer(pimple);
            while (outer.next({}, [&](const std::string& s) { log.line(s); })) {
                flow.solve_alpha(time, outer.final());
                flow.predict_momentum(outer.final());
                for (int corr = 1; corr <= pimple.n_correctors(); ++corr) flow.correct_pressure(corr == pimple.n_correctors());
                flow.correct_turbulence(outer.final());
            }
            flow.check_finite();
            const double volume = flow.phase_volume();
            log.line("Phase-1 volume = " + fmt(volume) + " m^3, relative change since the start = " +
                     fmt(volume0 > 0 ? (volume - volume0) / volume0 : 0.0));
            if (froude::stop_requested(comm)) {
                log.line("Stop requested (signal): writing time " + time.name());
                time.request_write_and_stop();
            }
            functions.execute(time, log);
            if (time.is_write_time()) {
                flow.write(time, control.write_precision, control.write_binary);
                if (bodies) bodies->write(cs.time_root() / time.name(), time.name());
                functions.write_fields(cs.time_root() / time.name(), time.name(), control.write_precision, control.write_binary);
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            log.line("ExecutionTime = " + froude::format_scalar(static_cast<double>(std::clock()) / CLOCKS_PER_SEC, 6) +
                     " s  ClockTime = " + std::to_string(std::lround(wall)) + " s\n");
            log.progress(time.value(), t0, control.end_time, wall);
            if (time.finished()) break;
        }
        for (const auto& line : fv.solver_setup_summary()) log.line(line);
        return run.finish();
    });
}
