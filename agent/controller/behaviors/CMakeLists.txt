# hamr::agent_behaviors — the Controller's soccer behaviors (thesis §4.2.1.1):
# UBF leaves that vote from the WorldState with the RCSS physics of BodyModel.
hamr_add_library(agent_behaviors
  SOURCES
    accelerate_ball_to_velocity.cpp
    align_neck_with_body.cpp
    block_ball_holder.cpp
    body_model.cpp
    catch_ball.cpp
    choose_view_width.cpp
    clear_ball.cpp
    defend_goal_line.cpp
    direct_pass.cpp
    dribble.cpp
    freeze_ball.cpp
    goalie_reach.cpp
    go_to.cpp
    hold_ball.cpp
    intercept.cpp
    intercept_close.cpp
    intercept_scoring_attempt.cpp
    interception.cpp
    kick_ball_close_to_body.cpp
    kick_planner.cpp
    kick_to.cpp
    leading_pass.cpp
    mark.cpp
    move_to_pos.cpp
    move_to_pos_along_line.cpp
    outplay_opponent.cpp
    pass.cpp
    scan_field.cpp
    search_ball.cpp
    situation.cpp
    tackle.cpp
    teleport_to_pos.cpp
    through_pass.cpp
    turn_neck_to_object.cpp
    turn_with_ball_to.cpp
  DEPS hamr::agent_controller hamr::agent_world hamr::rcss_params hamr::rcss_geometry
       hamr::rcss_commands hamr::rcss_core Eigen3::Eigen)
