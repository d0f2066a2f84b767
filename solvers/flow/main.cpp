// froude flow: incompressible flow, transient (PISO as icoFoam, PIMPLE as pimpleFoam) or steady
// (SIMPLE as simpleFoam), chosen by the dictionary present in system/fvSolution; laminar or RAS
// as constant/turbulenceProperties says.
#include <chrono>
#include <ctime>

#include "froude/core/algorithms/incompressible_flow.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/io/run_control.hpp"
#include "froude/core/io/time.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/output/force_function_objects.hpp"
#include "froude/core/output/function_objects.hpp"
#include "froude/core/parallel/parallel_run.hpp"
#include "froude/core/output/wall_function_objects.hpp"
#include "froude/core/turbulence/wall_functions.hpp"
#include "froude/overset/overset_mesh.hpp"
#include "froude/ship/case_mesh_motion.hpp"

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto run = froude::RunContext::from_command_line(
            argc, argv, "flow", "Incompressible flow, laminar or RAS (icoFoam, pimpleFoam and simpleFoam cases).",
            [](froude::CommandLine& cl) {
                cl.flag("listSchemes", "print the fvSchemes keys the run used, at the end");
                froude::add_parallel_option(cl);
            });
        if (run.help_requested()) return 0;
        const froude::Communicator& comm = froude::start_parallel(run);
        froude::Case& cs = run.case_dir();
        froude::Log& log = run.log();
        const auto control = froude::RunControl::from_dict(cs.dict("system/controlDict"));
        log.set_precision(control.write_precision);  // as OpenFOAM's log
        const auto [t0, t0_name] = cs.start_time(control);
        froude::PolyMesh mesh = froude::read_poly_mesh(cs.time_root() / "constant" / "polyMesh");
        froude::Time time(control, t0);
        froude::FvContext fv(mesh, cs.dict("system/fvSchemes"), time, comm);
        // A moving mesh (constant/dynamicMeshDict): prescribed solid-body motion of zones, or zones following
        // rigid bodies (rigidBodyMotion); moved to the start time now.
        froude::ship::CaseMeshMotion motion(cs, mesh, fv, t0_name, t0, log, froude::ship::BodyMeshMotion::Density::kinematic);
        froude::ship::BodyMeshMotion* bodies = motion.bodies();
        froude::BcRegistries bcs;
        froude::register_bcs(bcs);
        froude::register_turbulence_bcs(bcs);
        const froude::PimpleControl pimple(cs.dict("system/fvSolution"), mesh);
        const bool steady = pimple.mode() == froude::CouplingMode::simple;
        log.line(pimple.banner());
        froude::FvSources sources({cs, fv, log}, froude::core_source_registry());
        // Overset (constant/dynamicMeshDict: dynamicOversetFvMesh): the cells' coupling before any equation.
        const auto overset = froude::overset::OversetMesh::from_case(cs, mesh, bcs, t0_name, log);
        if (overset && comm.parallel()) {
            // Donors are searched on this process's cells only: a decomposed overset case would be wrong.
            cs.dict("constant/dynamicMeshDict").at("dynamicFvMesh").fail("an overset mesh runs on one process only (for now)", "a serial run");
        }
        if (overset) overset->update(fv, log);
        froude::IncompressibleFlow flow(cs, fv, pimple, bcs, sources, t0_name, log);
        if (overset) {
            flow.add_output(overset->cell_types());
            flow.add_output(*overset->zone_id());
        }
        if (flow.restore(t0_name, time)) log.line("Continuing exactly from froude/" + t0_name + ".h5 (full-precision state)");
        froude::FieldSet field_set{{&flow.p()}, {&flow.U()}};
        for (const froude::VolField<froude::scalar>* f : flow.turbulence().fields()) field_set.scalars.push_back(f);
        froude::FunctionObjects functions(cs.dict("system/controlDict"), mesh, cs.root(), t0_name, field_set, comm);
        froude::add_wall_function_objects(functions, cs.dict("system/controlDict"), flow.turbulence(), cs.root(), t0_name);
        froude::add_force_function_objects(functions, cs.dict("system/controlDict"), flow.turbulence(), flow.p(), cs.root(), t0_name);
        if (const std::string w = control.function_objects_warning(); !w.empty()) log.line(w);
        run.check_inputs();

        const auto wall0 = std::chrono::steady_clock::now();
        auto adjust_dt = [&] {
            if (!control.adjust_time_step) return;
            const double co = flow.courant().max;
            const double max_fact = control.max_co / (co + 1e-15);
            time.set_delta_t(std::min(std::min(max_fact, 1.0 + 0.1 * max_fact), 1.2) * time.delta_t());
            log.line("deltaT = " + froude::format_scalar(time.delta_t(), log.precision()));
        };
        // Courant numbers: reported where OpenFOAM reports them (pimpleFoam before advancing,
        // icoFoam after); above 1000 the run is diverging and stops.
        auto report_courant = [&] {
            const auto co = flow.courant();
            log.line("Courant Number mean: " + froude::format_scalar(co.mean, log.precision()) + " max: " +
                     froude::format_scalar(co.max, log.precision()));
            return co.max;
        };
        auto diverging = [&](double co, const std::string& when) {
            if (co > 1e3) {
                throw froude::NumericalError("Courant number " + froude::format_scalar(co, 6) + " " + when + " " + time.name() +
                                             ": the solution diverges (the last written time is kept; reduce deltaT or maxCo)");
            }
        };
        log.line("\nStarting time loop\n");
        while (true) {
            adjust_dt();
            if (pimple.mode() == froude::CouplingMode::pimple) diverging(report_courant(), "at time");
            if (!time.advance()) break;
            log.line("Time = " + time.name() + "\n");
            flow.start_step();
            if (motion.moving()) {
                // The mesh moves once per step, before the outer correctors (moveMeshOuterCorrectors no);
                // bodies first take the forces of the last step to the step's end.
                if (bodies) bodies->step(time.delta_t(), flow.turbulence(), flow.p());
                motion.move(time.value());
                const std::shared_ptr<const froude::CellCoupling> previous = overset ? overset->shared_coupling() : nullptr;
                if (overset) overset->update(fv, log);
                flow.mesh_moved(previous.get());
            }
            if (pimple.mode() == froude::CouplingMode::piso) diverging(report_courant(), "at time");
            froude::PimpleLoop outer(pimple);
            while (outer.next(flow.step_residuals(), [&](const std::string& s) { log.line(s); })) {
                flow.predict_momentum(outer.final());
                for (int corr = 1; corr <= pimple.n_correctors(); ++corr) flow.correct_pressure(corr == pimple.n_correctors());
                flow.correct_turbulence(outer.final());
            }
            // Divergence is caught before anything of this step is written.
            flow.check_finite();
            if (!steady) diverging(flow.courant().max, "at the end of time");
            if (froude::stop_requested(comm)) {
                log.line("Stop requested (signal): writing time " + time.name());
                time.request_write_and_stop();
            }
            // Converged SIMPLE writes and ends (OpenFOAM's writeAndEnd): the function objects see a write time.
            const bool converged = steady && pimple.residuals_converged(flow.initial_residuals());
            if (converged) time.request_write_and_stop();
            functions.execute(time, log);
            if (time.is_write_time()) {
                flow.write(time, control.write_precision, control.write_binary);
                if (bodies) bodies->write(cs.time_root() / time.name(), time.name());
                functions.write_fields(cs.time_root() / time.name(), time.name(), control.write_precision, control.write_binary);
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            log.line("ExecutionTime = " + froude::format_scalar(static_cast<double>(std::clock()) / CLOCKS_PER_SEC, 6) +
                     " s  ClockTime = " + std::to_string(std::lround(wall)) + " s\n");
            // simpleFoam reports convergence after the step's timings.
            if (converged) log.line("\nSIMPLE solution converged in " + time.name() + " iterations\n");
            log.progress(time.value(), t0, control.end_time, wall);
            if (time.finished() || converged) break;
        }
        for (const auto& line : fv.solver_setup_summary()) log.line(line);
        if (run.args().has("listSchemes")) log.line(fv.schemes().requested_report());
        return run.finish();
    });
}
