"""The Walker robot: MJCF names (`names`), the model in MuJoCo and Pinocchio and the maps between
them (`walker`), the model checker (`model_check`) and still images (`render`).

Nothing is imported here, so `walker_sim.robot.names` can be used without loading MuJoCo.
"""
