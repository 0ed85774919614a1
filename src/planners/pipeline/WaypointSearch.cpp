#include "ompl_mcoa/planners/pipeline/WaypointSearch.h"

namespace og = ompl::geometric;

namespace ompl_mcoa
{
    WaypointSearch::WaypointSearch(optim::Algorithm &algorithm, const optim::Restarts::Settings &restarts, Frame frame)
      : restarts_(algorithm, restarts), frame_(frame)
    {
    }

    void WaypointSearch::setProblem(std::unique_ptr<WaypointProblem> problem)
    {
        if (problem_)
            earlier_ += problem_->fitnessCalls();
        problem_ = std::move(problem);
        restarts_.setProblem(*problem_, frame_ == Frame::Line ? problem_->straightLine() : std::vector<double>());
    }

    og::PathGeometric WaypointSearch::decode(const double *y) const
    {
        const std::vector<double> x = frame().toBase(y);
        return problem_->decode(x.data());
    }

    og::PathGeometric WaypointSearch::represent(const og::PathGeometric &path) const
    {
        return decode(encodeInFrame(path).data());
    }
}  // namespace ompl_mcoa
