openapi: 3.1.0
info:
  title: compass-gait
  description: 'Gait computations of a point-mass compass-gait walker controlled by ankle push-off and foot placement (Bhounsule): steady gaits, one-step control, reachability, capture point, multi-step plans, simulations and the paper''s figures. Every number is non-dimensional (length / ℓ, time / √(ℓ/g), speed / √(gℓ), impulse / (M√(gℓ)), energy / (Mgℓ), force / (Mg)) unless its key ends in a unit; angles are in radians. Errors are RFC 9457 problem details.'
  license:
    name: MIT OR Apache-2.0
    identifier: MIT OR Apache-2.0
  version: 0.1.0
servers:
- url: /
  description: This server
paths:
  /:
    get:
      tags:
      - operations
      summary: The home page.
      description: 'A self-contained HTML page: what the service does, the four figures inline, a form that solves a steady gait through `POST /gait`, a second that plans a walk over a curb through `POST /control/plan` and draws it, and curl examples.'
      operationId: index
      responses:
        '200':
          description: 'An HTML page: the service, its figures, a steady-gait form and a curb-plan form'
          content:
            text/html; charset=utf-8:
              schema:
                type: string
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
  /capture:
    post:
      tags:
      - control
      summary: 'The one-step capture point (Fig 6): where to step, without push-off, to stop upright.'
      description: The step of zero push-off that brings the walker from mid-stance speed `speed` to rest upright over its new foot (§5.5). Above about 0.79 no such step exists (422, `takeoff_before_heel_strike`).
      operationId: post_capture
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CaptureRequest'
            examples:
              a push:
                value:
                  speed: 0.5
              in metres:
                value:
                  speed: 0.5
                  units:
                    leg_length_m: 0.9
        required: true
      responses:
        '200':
          description: The capture step
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CaptureOut'
        '400':
          $ref: '#/components/responses/BadRequest'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
  /control:
    post:
      tags:
      - control
      summary: |-
        One-step (dead-beat) control: the foot placement and push-off that take the walker from
        the measured mid-stance speed to the target at the next mid-stance.
      description: 'Given the measured mid-stance speed and a nominal gait, the step (θ, P) that makes the next mid-stance speed equal `target_speed` (default the nominal w₀), chosen by `strategy`, within `limits`. `measured_speeds` instead of `measured_speed` asks for a batch: one answer or one problem per entry, in order. A batch of more than 16 entries (`--max-light-batch`) is admitted as a heavy request: past the heavy endpoints'' limits it is shed with 503 and `Retry-After`.'
      operationId: post_control
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ControlRequest'
            examples:
              a batch:
                value:
                  measured_speeds:
                  - 0.2
                  - 0.3
                  - 0.4
                  - 0.9
                  nominal:
                    speed: 0.41
                    step_length: 0.73
                  strategy: push_off
              optimal within limits:
                value:
                  limits:
                    max_push_off: 0.5
                    min_ground_force: 0.02
                  measured_speed: 0.8
                  nominal:
                    human_speed_mps: 1.3
                  strategy: optimal
              switching, after a push:
                value:
                  measured_speed: 0.45
                  nominal:
                    speed: 0.41
                    step_length: 0.73
        required: true
      responses:
        '200':
          description: The step (or, for a batch, one entry per speed)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ControlOut'
        '400':
          $ref: '#/components/responses/BadRequest'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /control/plan:
    post:
      tags:
      - control
      summary: |-
        The fewest feasible steps (up to `max_steps`) that bring the walker to the target within the
        limits; or, with `horizon`, exactly N steps of least energy over the terrain, on time.
      description: |-
        Without `horizon`, multi-step recovery: the fewest feasible steps, at most `max_steps` (default 10, at most 1000), each chosen by the optimal controller with `objective`, that take the walker from `measured_speed` to `target_speed` within `limits`. A plan that falls short is an answer (`reached: false`, with the closest approach and the reason).

        With `horizon: N` (at most 200), an N-step plan of least energy: the speeds, half-angles and push-offs of N chained steps over `terrain` (at most N heights; level past the list) from `measured_speed` to `target_speed` (default the nominal w₀), arriving after `arrival_time` and covering `distance` when asked, that minimise `objective` (`least_work`: Σ P²/2; `energy_time`: Σ P²/2 + `time_cost` · Σ T) with every step within `limits` (`min_half_angle` = `max_half_angle` fixes the step length; with it free, give a `distance` or a `min_half_angle` above 0). The global optimum to the grid's resolution (dynamic programming over the intermediate speeds), refined by Newton to a KKT residual of at most 1e-12 (1e-9 where rounding stops it first): `optimality` gives the residual and the tolerance met, `residuals` how far each constraint is. A plan no steps can make is a 422 whose `reason` says which constraint fails (`arrival_time_unreachable`, `distance_unreachable`, `target_unreachable`, `step_too_steep`). `compare: reactive` adds the plan of a walker that keeps its nominal controls until it has taken the first step that is not level, then plans the rest.
      operationId: post_plan
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/PlanRequest'
            examples:
              a curb in 15 steps, both inputs free:
                value:
                  arrival_time: 26.65189332092083
                  distance: 11.06397232499395
                  horizon: 15
                  measured_speed: 0.3742861601411043
                  nominal:
                    human_speed_mps: 1.3
                  terrain:
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0.075
              a curb in 15 steps, on time, step length fixed:
                value:
                  arrival_time: 26.65189332092083
                  compare: reactive
                  horizon: 15
                  limits:
                    max_half_angle: 0.3777166925720617
                    min_half_angle: 0.3777166925720617
                  measured_speed: 0.3742861601411043
                  nominal:
                    human_speed_mps: 1.3
                  terrain:
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0.075
              recover from a hard push:
                value:
                  measured_speed: 0.9
                  nominal:
                    human_speed_mps: 1.3
              within actuator limits:
                value:
                  limits:
                    max_push_off: 0.3
                  max_steps: 20
                  measured_speed: 0.1
                  nominal:
                    human_speed_mps: 1.3
        required: true
      responses:
        '200':
          description: 'The plan: without `horizon` the fewest steps (reached or not), with it the N-step plan; with `horizon` and `Accept: image/svg+xml`, the plan drawn (speed, push-off and step length by step, the ground beneath, the reactive plan beside it with `compare`)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PlanAnswer'
            image/svg+xml:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/BadRequest'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /control/table:
    post:
      tags:
      - control
      summary: |-
        A controller tabulated over evenly spaced measured speeds, as an embedded controller
        interpolates it; each row has the step or the reason there is none. JSON, or CSV with
        `Accept: text/csv`.
      description: 'The controller''s answer at `count` evenly spaced measured speeds from `from_speed` to `to_speed` (at most 10000 rows by default: `--max-table-rows`), each aimed at `target_speed`. In CSV the columns are the JSON row''s keys; with `units`, the SI values follow as extra columns named by their keys.'
      operationId: post_table
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/TableRequest'
            examples:
              the switching controller:
                value:
                  count: 9
                  from_speed: 0.1
                  nominal:
                    human_speed_mps: 1.3
                  to_speed: 0.9
        required: true
      responses:
        '200':
          description: The table
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/TableOut'
            text/csv; charset=utf-8:
              schema:
                type: string
              example: measured_speed,ok,half_angle,...
        '400':
          $ref: '#/components/responses/BadRequest'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /figures/basin:
    get:
      tags:
      - figures
      summary: Fig 5 data
      description: 'Fig 5 data: the one-step basin of attraction, its four edges, and with `grid=true` the reachable/unreachable grid (computed in parallel). The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper''s §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).'
      operationId: get_basin
      parameters:
      - name: gravity_mps2
        in: query
        description: Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: grid
        in: query
        description: |-
          Also compute the reachable/unreachable grid, `resolution` × `resolution` cells over
          the axes (JSON and CSV only; default false).
        required: false
        schema:
          type: boolean
      - name: half_angle
        in: query
        description: θ₀, half the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
      - name: human_speed_mps
        in: query
        description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
        required: false
        schema:
          type: number
          format: double
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
      - name: interleg_angle
        in: query
        description: 2θ₀, the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
      - name: leg_length_m
        in: query
        description: Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: max_from_speed
        in: query
        description: The largest wᵢ on the horizontal axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: max_to_speed
        in: query
        description: The largest wᵢ₊₁ on the vertical axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: midstance_speed
        in: query
        description: w₀, the stance-leg angular speed at mid-stance.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      - name: min_from_speed
        in: query
        description: The smallest wᵢ on the horizontal axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: min_to_speed
        in: query
        description: The smallest wᵢ₊₁ on the vertical axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: push_off
        in: query
        description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          minimum: 0
      - name: resolution
        in: query
        description: |-
          Samples along the right edge, and with `grid` per grid axis (default 201; at most
          10001, or 1000 with a grid).
        required: false
        schema:
          type: integer
          maximum: 10001
          minimum: 2
      - name: slope
        in: query
        description: |-
          The uniform slope the gait walks, rad, uphill positive (default 0: level). With
          it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
        required: false
        schema:
          type: number
          format: double
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
      - name: speed
        in: query
        description: V₀ = D₀/T₀, the average forward speed.
        required: false
        schema:
          type: number
          format: double
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
      - name: step_length
        in: query
        description: D₀ = 2 sin θ₀, the step length (leg lengths).
        required: false
        schema:
          type: number
          format: double
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
      - name: step_time
        in: query
        description: T₀, the step time.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      responses:
        '200':
          description: 'The figure''s data (CSV: `edge,from_speed,to_speed` for the edges, or with `grid=true` `from_speed,to_speed,reachable`, one row a cell)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/BasinOut'
            text/csv; charset=utf-8:
              schema:
                type: string
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /figures/basin.svg:
    get:
      tags:
      - figures
      summary: Fig 5 drawn
      description: 'Fig 5 drawn: the basin grey, its right edge, steady walking on the red dashed diagonal (the grid is not drawn). The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper''s §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).'
      operationId: get_basin_svg
      parameters:
      - name: gravity_mps2
        in: query
        description: Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: grid
        in: query
        description: |-
          Also compute the reachable/unreachable grid, `resolution` × `resolution` cells over
          the axes (JSON and CSV only; default false).
        required: false
        schema:
          type: boolean
      - name: half_angle
        in: query
        description: θ₀, half the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
      - name: human_speed_mps
        in: query
        description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
        required: false
        schema:
          type: number
          format: double
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
      - name: interleg_angle
        in: query
        description: 2θ₀, the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
      - name: leg_length_m
        in: query
        description: Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: max_from_speed
        in: query
        description: The largest wᵢ on the horizontal axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: max_to_speed
        in: query
        description: The largest wᵢ₊₁ on the vertical axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: midstance_speed
        in: query
        description: w₀, the stance-leg angular speed at mid-stance.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      - name: min_from_speed
        in: query
        description: The smallest wᵢ on the horizontal axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: min_to_speed
        in: query
        description: The smallest wᵢ₊₁ on the vertical axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: push_off
        in: query
        description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          minimum: 0
      - name: resolution
        in: query
        description: |-
          Samples along the right edge, and with `grid` per grid axis (default 201; at most
          10001, or 1000 with a grid).
        required: false
        schema:
          type: integer
          maximum: 10001
          minimum: 2
      - name: slope
        in: query
        description: |-
          The uniform slope the gait walks, rad, uphill positive (default 0: level). With
          it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
        required: false
        schema:
          type: number
          format: double
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
      - name: speed
        in: query
        description: V₀ = D₀/T₀, the average forward speed.
        required: false
        schema:
          type: number
          format: double
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
      - name: step_length
        in: query
        description: D₀ = 2 sin θ₀, the step length (leg lengths).
        required: false
        schema:
          type: number
          format: double
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
      - name: step_time
        in: query
        description: T₀, the step time.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      responses:
        '200':
          description: The figure as SVG
          content:
            image/svg+xml:
              schema:
                type: string
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /figures/capture:
    get:
      tags:
      - figures
      summary: Fig 6 data
      description: 'Fig 6 data: the capture step against the mid-stance speed, and the speed where it stops existing. The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper''s §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).'
      operationId: get_capture
      parameters:
      - name: gravity_mps2
        in: query
        description: Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: half_angle
        in: query
        description: θ₀, half the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
      - name: human_speed_mps
        in: query
        description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
        required: false
        schema:
          type: number
          format: double
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
      - name: interleg_angle
        in: query
        description: 2θ₀, the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
      - name: leg_length_m
        in: query
        description: Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: max_speed
        in: query
        description: The largest speed on the horizontal axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: midstance_speed
        in: query
        description: w₀, the stance-leg angular speed at mid-stance.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      - name: min_speed
        in: query
        description: The smallest speed on the horizontal axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: push_off
        in: query
        description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          minimum: 0
      - name: resolution
        in: query
        description: Samples along the axis, both ends included (default 201).
        required: false
        schema:
          type: integer
          maximum: 10001
          minimum: 2
      - name: slope
        in: query
        description: |-
          The uniform slope the gait walks, rad, uphill positive (default 0: level). With
          it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
        required: false
        schema:
          type: number
          format: double
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
      - name: speed
        in: query
        description: V₀ = D₀/T₀, the average forward speed.
        required: false
        schema:
          type: number
          format: double
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
      - name: step_height
        in: query
        description: |-
          Fig 3 only: the controllers with a step of this height (per ℓ) ahead of every step,
          around the level nominal gait; its drawing shows level ground beside it.
        required: false
        schema:
          type: number
          format: double
          example: 0.075
          exclusiveMaximum: 2
          exclusiveMinimum: -2
      - name: step_length
        in: query
        description: D₀ = 2 sin θ₀, the step length (leg lengths).
        required: false
        schema:
          type: number
          format: double
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
      - name: step_time
        in: query
        description: T₀, the step time.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      responses:
        '200':
          description: 'The figure''s data (CSV: `measured_speed,half_angle,step_length`, one row a sample, empty cells past the edge)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CaptureFigureOut'
            text/csv; charset=utf-8:
              schema:
                type: string
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /figures/capture.svg:
    get:
      tags:
      - figures
      summary: Fig 6 drawn
      description: 'Fig 6 drawn: the capture step length against the speed, ending at its edge. The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper''s §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).'
      operationId: get_capture_svg
      parameters:
      - name: gravity_mps2
        in: query
        description: Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: half_angle
        in: query
        description: θ₀, half the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
      - name: human_speed_mps
        in: query
        description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
        required: false
        schema:
          type: number
          format: double
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
      - name: interleg_angle
        in: query
        description: 2θ₀, the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
      - name: leg_length_m
        in: query
        description: Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: max_speed
        in: query
        description: The largest speed on the horizontal axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: midstance_speed
        in: query
        description: w₀, the stance-leg angular speed at mid-stance.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      - name: min_speed
        in: query
        description: The smallest speed on the horizontal axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: push_off
        in: query
        description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          minimum: 0
      - name: resolution
        in: query
        description: Samples along the axis, both ends included (default 201).
        required: false
        schema:
          type: integer
          maximum: 10001
          minimum: 2
      - name: slope
        in: query
        description: |-
          The uniform slope the gait walks, rad, uphill positive (default 0: level). With
          it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
        required: false
        schema:
          type: number
          format: double
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
      - name: speed
        in: query
        description: V₀ = D₀/T₀, the average forward speed.
        required: false
        schema:
          type: number
          format: double
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
      - name: step_height
        in: query
        description: |-
          Fig 3 only: the controllers with a step of this height (per ℓ) ahead of every step,
          around the level nominal gait; its drawing shows level ground beside it.
        required: false
        schema:
          type: number
          format: double
          example: 0.075
          exclusiveMaximum: 2
          exclusiveMinimum: -2
      - name: step_length
        in: query
        description: D₀ = 2 sin θ₀, the step length (leg lengths).
        required: false
        schema:
          type: number
          format: double
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
      - name: step_time
        in: query
        description: T₀, the step time.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      responses:
        '200':
          description: The figure as SVG
          content:
            image/svg+xml:
              schema:
                type: string
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /figures/controllers:
    get:
      tags:
      - figures
      summary: Fig 3 data
      description: 'Fig 3 data: push-off control''s P and step-length control''s θ against the measured speed around the nominal gait, and where each controller and the switching controller answer, with the edges computed from the model. The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper''s §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).'
      operationId: get_controllers
      parameters:
      - name: gravity_mps2
        in: query
        description: Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: half_angle
        in: query
        description: θ₀, half the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
      - name: human_speed_mps
        in: query
        description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
        required: false
        schema:
          type: number
          format: double
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
      - name: interleg_angle
        in: query
        description: 2θ₀, the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
      - name: leg_length_m
        in: query
        description: Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: max_speed
        in: query
        description: The largest speed on the horizontal axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: midstance_speed
        in: query
        description: w₀, the stance-leg angular speed at mid-stance.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      - name: min_speed
        in: query
        description: The smallest speed on the horizontal axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: push_off
        in: query
        description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          minimum: 0
      - name: resolution
        in: query
        description: Samples along the axis, both ends included (default 201).
        required: false
        schema:
          type: integer
          maximum: 10001
          minimum: 2
      - name: slope
        in: query
        description: |-
          The uniform slope the gait walks, rad, uphill positive (default 0: level). With
          it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
        required: false
        schema:
          type: number
          format: double
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
      - name: speed
        in: query
        description: V₀ = D₀/T₀, the average forward speed.
        required: false
        schema:
          type: number
          format: double
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
      - name: step_height
        in: query
        description: |-
          Fig 3 only: the controllers with a step of this height (per ℓ) ahead of every step,
          around the level nominal gait; its drawing shows level ground beside it.
        required: false
        schema:
          type: number
          format: double
          example: 0.075
          exclusiveMaximum: 2
          exclusiveMinimum: -2
      - name: step_length
        in: query
        description: D₀ = 2 sin θ₀, the step length (leg lengths).
        required: false
        schema:
          type: number
          format: double
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
      - name: step_time
        in: query
        description: T₀, the step time.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      responses:
        '200':
          description: 'The figure''s data (CSV: `measured_speed,push_off,half_angle,switching`, one row a sample, empty cells where a controller has no answer)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ControllersOut'
            text/csv; charset=utf-8:
              schema:
                type: string
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /figures/controllers.svg:
    get:
      tags:
      - figures
      summary: Fig 3 drawn
      description: 'Fig 3 drawn: push-off control blue dashed, step-length control red solid, grey where the switching controller answers, white where it has no one-step answer. The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper''s §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).'
      operationId: get_controllers_svg
      parameters:
      - name: gravity_mps2
        in: query
        description: Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: half_angle
        in: query
        description: θ₀, half the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
      - name: human_speed_mps
        in: query
        description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
        required: false
        schema:
          type: number
          format: double
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
      - name: interleg_angle
        in: query
        description: 2θ₀, the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
      - name: leg_length_m
        in: query
        description: Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: max_speed
        in: query
        description: The largest speed on the horizontal axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: midstance_speed
        in: query
        description: w₀, the stance-leg angular speed at mid-stance.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      - name: min_speed
        in: query
        description: The smallest speed on the horizontal axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: push_off
        in: query
        description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          minimum: 0
      - name: resolution
        in: query
        description: Samples along the axis, both ends included (default 201).
        required: false
        schema:
          type: integer
          maximum: 10001
          minimum: 2
      - name: slope
        in: query
        description: |-
          The uniform slope the gait walks, rad, uphill positive (default 0: level). With
          it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
        required: false
        schema:
          type: number
          format: double
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
      - name: speed
        in: query
        description: V₀ = D₀/T₀, the average forward speed.
        required: false
        schema:
          type: number
          format: double
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
      - name: step_height
        in: query
        description: |-
          Fig 3 only: the controllers with a step of this height (per ℓ) ahead of every step,
          around the level nominal gait; its drawing shows level ground beside it.
        required: false
        schema:
          type: number
          format: double
          example: 0.075
          exclusiveMaximum: 2
          exclusiveMinimum: -2
      - name: step_length
        in: query
        description: D₀ = 2 sin θ₀, the step length (leg lengths).
        required: false
        schema:
          type: number
          format: double
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
      - name: step_time
        in: query
        description: T₀, the step time.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      responses:
        '200':
          description: The figure as SVG
          content:
            image/svg+xml:
              schema:
                type: string
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /figures/feasible-region:
    get:
      tags:
      - figures
      summary: Fig 4 data
      description: 'Fig 4 data: the feasible steady gaits in the (w₀, θ₀) plane, below θ₀ = arccos((w₀² + 2)/3) (the corrected Eqn 14), with the nominal gait. The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper''s §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).'
      operationId: get_feasible_region
      parameters:
      - name: gravity_mps2
        in: query
        description: Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: half_angle
        in: query
        description: θ₀, half the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
      - name: human_speed_mps
        in: query
        description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
        required: false
        schema:
          type: number
          format: double
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
      - name: interleg_angle
        in: query
        description: 2θ₀, the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
      - name: leg_length_m
        in: query
        description: Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: max_speed
        in: query
        description: The largest speed on the horizontal axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: midstance_speed
        in: query
        description: w₀, the stance-leg angular speed at mid-stance.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      - name: min_speed
        in: query
        description: The smallest speed on the horizontal axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: push_off
        in: query
        description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          minimum: 0
      - name: resolution
        in: query
        description: Samples along the axis, both ends included (default 201).
        required: false
        schema:
          type: integer
          maximum: 10001
          minimum: 2
      - name: slope
        in: query
        description: |-
          The uniform slope the gait walks, rad, uphill positive (default 0: level). With
          it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
        required: false
        schema:
          type: number
          format: double
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
      - name: speed
        in: query
        description: V₀ = D₀/T₀, the average forward speed.
        required: false
        schema:
          type: number
          format: double
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
      - name: step_height
        in: query
        description: |-
          Fig 3 only: the controllers with a step of this height (per ℓ) ahead of every step,
          around the level nominal gait; its drawing shows level ground beside it.
        required: false
        schema:
          type: number
          format: double
          example: 0.075
          exclusiveMaximum: 2
          exclusiveMinimum: -2
      - name: step_length
        in: query
        description: D₀ = 2 sin θ₀, the step length (leg lengths).
        required: false
        schema:
          type: number
          format: double
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
      - name: step_time
        in: query
        description: T₀, the step time.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      responses:
        '200':
          description: 'The figure''s data (CSV: `midstance_speed,half_angle`, one row a sample)'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FeasibleRegionOut'
            text/csv; charset=utf-8:
              schema:
                type: string
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /figures/feasible-region.svg:
    get:
      tags:
      - figures
      summary: Fig 4 drawn
      description: 'Fig 4 drawn: the feasible region grey, its boundary, the nominal gait marked. The nominal gait is named by query parameters as a `gait` object is (exactly two quantities, or `human_speed_mps` alone with `leg_length_m` and `gravity_mps2`); without them it is the paper''s §5.1 human gait (1.3 m/s, g = 10 m/s², ℓ = 1 m). Unknown parameters are refused (422, pointer `/name`).'
      operationId: get_feasible_region_svg
      parameters:
      - name: gravity_mps2
        in: query
        description: Gravity g in m/s² for `human_speed_mps` (default 10, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: half_angle
        in: query
        description: θ₀, half the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
      - name: human_speed_mps
        in: query
        description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
        required: false
        schema:
          type: number
          format: double
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
      - name: interleg_angle
        in: query
        description: 2θ₀, the inter-leg angle at heel-strike, rad.
        required: false
        schema:
          type: number
          format: double
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
      - name: leg_length_m
        in: query
        description: Leg length ℓ in m for `human_speed_mps` (default 1, the paper's).
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000000000
          minimum: 1e-12
      - name: max_speed
        in: query
        description: The largest speed on the horizontal axis (default 1).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: midstance_speed
        in: query
        description: w₀, the stance-leg angular speed at mid-stance.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      - name: min_speed
        in: query
        description: The smallest speed on the horizontal axis (default 0).
        required: false
        schema:
          type: number
          format: double
          maximum: 1
          minimum: 0
      - name: push_off
        in: query
        description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          minimum: 0
      - name: resolution
        in: query
        description: Samples along the axis, both ends included (default 201).
        required: false
        schema:
          type: integer
          maximum: 10001
          minimum: 2
      - name: slope
        in: query
        description: |-
          The uniform slope the gait walks, rad, uphill positive (default 0: level). With
          it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
        required: false
        schema:
          type: number
          format: double
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
      - name: speed
        in: query
        description: V₀ = D₀/T₀, the average forward speed.
        required: false
        schema:
          type: number
          format: double
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
      - name: step_height
        in: query
        description: |-
          Fig 3 only: the controllers with a step of this height (per ℓ) ahead of every step,
          around the level nominal gait; its drawing shows level ground beside it.
        required: false
        schema:
          type: number
          format: double
          example: 0.075
          exclusiveMaximum: 2
          exclusiveMinimum: -2
      - name: step_length
        in: query
        description: D₀ = 2 sin θ₀, the step length (leg lengths).
        required: false
        schema:
          type: number
          format: double
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
      - name: step_time
        in: query
        description: T₀, the step time.
        required: false
        schema:
          type: number
          format: double
          maximum: 1000000
          exclusiveMinimum: 0
      responses:
        '200':
          description: The figure as SVG
          content:
            image/svg+xml:
              schema:
                type: string
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
  /gait:
    post:
      tags:
      - gaits
      summary: The steady gait fixed by two quantities.
      description: 'A gait is named by exactly two independent quantities: at most one of `half_angle`, `interleg_angle`, `step_length`, and one or two of `midstance_speed`, `push_off`, `speed`, `step_time`; or `human_speed_mps` alone (the §5.1 gait, D₀ = 1.25 V₀^0.6, with `units`). The answer has every quantity of the gait, its energy and its ground-force margins; 422 with the failed margins when no feasible gait has the two values.'
      operationId: post_gait
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/GaitRequest'
            examples:
              half-angle and mid-stance speed:
                value:
                  half_angle: 0.3754
                  midstance_speed: 0.3702
              human walking, §5.1:
                value:
                  human_speed_mps: 1.3
                  units:
                    gravity_mps2: 10
              step length and speed:
                value:
                  speed: 0.41
                  step_length: 0.73
        required: true
      responses:
        '200':
          description: The gait
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/GaitOut'
        '400':
          $ref: '#/components/responses/BadRequest'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
  /healthz:
    get:
      tags:
      - operations
      summary: 'Liveness: 200 while the process serves requests.'
      description: 'Liveness: 200 while the process serves requests.'
      operationId: healthz
      responses:
        '200':
          description: Alive
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
  /metrics:
    get:
      tags:
      - operations
      summary: |-
        Prometheus metrics: request counts and latency histograms per route and status, solver
        failures by reason.
      description: 'Prometheus metrics in the text exposition format: `compass_gait_http_requests_total` and `compass_gait_http_request_duration_seconds` by method, route and status, `compass_gait_solver_failures_total` by reason.'
      operationId: metrics
      responses:
        '200':
          description: Prometheus text exposition format
          content:
            text/plain; version=0.0.4; charset=utf-8:
              schema:
                type: string
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
  /openapi.yaml:
    get:
      tags:
      - operations
      summary: The OpenAPI document, byte for byte the repository's `openapi.yaml`.
      description: 'This OpenAPI 3.1 document, as YAML: byte for byte the repository''s `openapi.yaml`.'
      operationId: openapi_yaml
      responses:
        '200':
          description: The OpenAPI 3.1 document, as YAML
          content:
            application/yaml:
              schema:
                type: string
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
  /reachability:
    post:
      tags:
      - control
      summary: |-
        Whether one step takes wᵢ to wᵢ₊₁ (the one-step basin of Fig 5), which half-angles do it,
        and a recommended step.
      description: 'The half-angle intervals over which some push-off within the limits takes `from_speed` to `to_speed` in one step with every margin held (at most two, each with its push-off range), and the step of least push-off work among them. An unreachable pair is an answer, not an error: no intervals, and `reason` says why.'
      operationId: post_reachability
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/ReachabilityRequest'
            examples:
              slow down within limits:
                value:
                  from_speed: 0.7
                  limits:
                    max_half_angle: 0.6
                  to_speed: 0.3
              speed up:
                value:
                  from_speed: 0.3
                  to_speed: 0.5
        required: true
      responses:
        '200':
          description: Reachable or not, and how
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ReachabilityOut'
        '400':
          $ref: '#/components/responses/BadRequest'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
  /readyz:
    get:
      tags:
      - operations
      summary: 'Readiness: 200 when the server takes new work, 503 once it is shutting down.'
      description: 'Readiness: 200 when the server takes new work, 503 once it is shutting down (SIGTERM): take it out of the load balancer.'
      operationId: readyz
      responses:
        '200':
          description: Ready
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          description: Shutting down
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
  /simulate:
    post:
      tags:
      - control
      summary: |-
        Walks `step_count` steps from `initial_speed` under a controller, with pushes at mid-stance
        and target changes; records every step, where it fell and why, and on request the hip path.
      description: 'A walk of `step_count` steps (at most 10000 by default) under `strategy`: at most one push (`disturbances`) and one target change (`target_changes`) a step, each at a step the walk takes. With `recovery: plan` a walker whose controller has no one-step answer re-plans (the fewest steps) and takes the plan''s first step. With `strategy: plan` and a `horizon` the walker uses no one-step controller: at every step it plans the least-energy `horizon` steps over the terrain ahead from the speed it measures (pushes included), as `/control/plan` does, and takes the first (receding horizon); `arrival_time` and `distance` are then the walk''s, and each plan gets what is left. Without pushes such a walk is its first plan, step by step. `trajectory` asks for the hip''s path, sampled every `dt`.'
      operationId: post_simulate
      requestBody:
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SimulateRequest'
            examples:
              a gait switch:
                value:
                  initial_speed: 0.37428616014110433
                  nominal:
                    human_speed_mps: 1.3
                  step_count: 4
                  strategy: optimal
                  target_changes:
                  - step: 2
                    target_speed: 0.5
              a hard push, recovered by a plan, with the hip path:
                value:
                  disturbances:
                  - delta_speed: 0.55
                    step: 1
                  initial_speed: 0.37428616014110433
                  nominal:
                    human_speed_mps: 1.3
                  recovery: plan
                  step_count: 6
                  strategy: optimal
                  trajectory:
                    dt: 0.1
              a push, recovered in one step:
                value:
                  disturbances:
                  - delta_speed: 0.15
                    step: 2
                  initial_speed: 0.37428616014110433
                  nominal:
                    human_speed_mps: 1.3
                  step_count: 6
              receding horizon over a curb, on time, pushed back at step 3:
                value:
                  arrival_time: 26.651893320920827
                  disturbances:
                  - delta_speed: -0.05
                    step: 3
                  horizon: 15
                  initial_speed: 0.37428616014110433
                  limits:
                    max_half_angle: 0.3777166925720617
                    min_half_angle: 0.3777166925720617
                  nominal:
                    human_speed_mps: 1.3
                  step_count: 15
                  strategy: plan
                  terrain:
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0
                  - 0.075
        required: true
      responses:
        '200':
          description: The walk
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SimulateOut'
        '400':
          $ref: '#/components/responses/BadRequest'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '408':
          $ref: '#/components/responses/RequestTimeout'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '431':
          $ref: '#/components/responses/HeaderFieldsTooLarge'
        '503':
          $ref: '#/components/responses/Overloaded'
components:
  schemas:
    AttemptOut:
      type: object
      description: The controls of the step that was tried and failed.
      required:
      - half_angle
      - push_off
      properties:
        half_angle:
          type: number
          format: double
          description: θ tried.
        push_off:
          type: number
          format: double
          description: P tried.
    BasinEdge:
      type: string
      description: 'An edge of the one-step basin (§5.4): `bottom` (wᵢ₊₁ = 0, excluded), `right` (the passive step on the take-off bound of Eqn 3), `top` (wᵢ₊₁ = 1, Eqn 7), `left` (wᵢ = 0, excluded).'
      enum:
      - bottom
      - right
      - top
      - left
    BasinEdgeOut:
      type: object
      description: One edge of the basin, as a polyline.
      required:
      - edge
      - points
      properties:
        edge:
          $ref: '#/components/schemas/BasinEdge'
          description: Which edge.
        points:
          type: array
          items:
            $ref: '#/components/schemas/SpeedPairOut'
          description: Its points, in counter-clockwise order around the basin.
    BasinGridOut:
      type: object
      description: The reachable and unreachable cells of the basin.
      required:
      - from_speeds
      - to_speeds
      - reachable
      properties:
        from_speeds:
          type: array
          items:
            type: number
            format: double
          description: wᵢ of each column.
        reachable:
          type: array
          items:
            type: array
            items:
              type: boolean
          description: |-
            `reachable[j][i]`: whether one step takes `from_speeds[i]` to `to_speeds[j]`, as
            `POST /reachability` would say.
        to_speeds:
          type: array
          items:
            type: number
            format: double
          description: wᵢ₊₁ of each row.
    BasinOut:
      type: object
      description: |-
        Fig 5: the one-step basin of attraction in the (wᵢ, wᵢ₊₁) plane, bounded by its four
        edges (the right one in closed form); with `grid=true` also a grid.
      required:
      - nominal
      - min_from_speed
      - max_from_speed
      - min_to_speed
      - max_to_speed
      - capture_speed
      - edges
      properties:
        capture_speed:
          type: number
          format: double
          description: 'Where the right edge meets wᵢ₊₁ = 0: the capture edge of Fig 6.'
        edges:
          type: array
          items:
            $ref: '#/components/schemas/BasinEdgeOut'
          description: 'The four edges, counter-clockwise: together a closed boundary of the basin.'
        grid:
          oneOf:
          - $ref: '#/components/schemas/BasinGridOut'
            description: The grid, when asked for with `grid=true`.
          - type: 'null'
        max_from_speed:
          type: number
          format: double
          description: The wᵢ axis, to.
        max_to_speed:
          type: number
          format: double
          description: The wᵢ₊₁ axis, to.
        min_from_speed:
          type: number
          format: double
          description: The wᵢ axis, from.
        min_to_speed:
          type: number
          format: double
          description: The wᵢ₊₁ axis, from.
        nominal:
          $ref: '#/components/schemas/GaitOut'
          description: The gait marked on the diagonal of steady gaits.
    BatchEntry:
      type: object
      description: 'One entry of a batch: the step, or the problem.'
      properties:
        problem:
          oneOf:
          - $ref: '#/components/schemas/Problem'
            description: Why not, when it has none.
          - type: 'null'
        step:
          oneOf:
          - $ref: '#/components/schemas/StepOut'
            description: The step, when the controller has one.
          - type: 'null'
    BatchOut:
      type: object
      description: The answers to a batch, in the order of `measured_speeds`.
      required:
      - results
      properties:
        results:
          type: array
          items:
            $ref: '#/components/schemas/BatchEntry'
          description: One entry per measured speed.
    CaptureEdgeOut:
      type: object
      description: Where the capture step stops existing.
      required:
      - measured_speed
      - half_angle
      - step_length
      properties:
        half_angle:
          type: number
          format: double
          description: θ of the capture step there, on the take-off bound of Eqn 3, rad.
        measured_speed:
          type: number
          format: double
          description: 'wᵢ at the edge: above it `POST /capture` answers 422 (`takeoff_before_heel_strike`).'
        step_length:
          type: number
          format: double
          description: D = 2 sin θ there.
    CaptureFigureOut:
      type: object
      description: 'Fig 6: the one-step capture step length against the mid-stance speed, and its edge.'
      required:
      - nominal
      - min_speed
      - max_speed
      - samples
      - edge
      properties:
        edge:
          $ref: '#/components/schemas/CaptureEdgeOut'
          description: The speed where the capture step stops existing (closed form).
        max_speed:
          type: number
          format: double
          description: The wᵢ axis, to.
        min_speed:
          type: number
          format: double
          description: The wᵢ axis, from.
        nominal:
          $ref: '#/components/schemas/GaitOut'
          description: The paper's nominal gait, for reference.
        samples:
          type: array
          items:
            $ref: '#/components/schemas/CaptureSampleOut'
          description: Each sampled wᵢ, as `POST /capture` answers it.
    CaptureOut:
      type: object
      description: |-
        The one-step capture point: the step, without push-off, that brings the walker to rest
        upright over its new foot.
      required:
      - measured_speed
      - half_angle
      - interleg_angle
      - step_length
      - push_off
      - next_speed
      - first_half_time
      - energy
      - ground_force
      properties:
        energy:
          $ref: '#/components/schemas/EnergyOut'
          description: The energy books.
        first_half_time:
          type: number
          format: double
          description: 'T½(wᵢ, θ): mid-stance to heel-strike (the rise to rest takes unbounded time).'
        ground_force:
          $ref: '#/components/schemas/GroundForceOut'
          description: The margins.
        half_angle:
          type: number
          format: double
          description: θ, rad.
        interleg_angle:
          type: number
          format: double
          description: 2θ, rad.
        measured_speed:
          type: number
          format: double
          description: wᵢ, the mid-stance speed to be captured.
        next_speed:
          type: number
          format: double
          description: wᵢ₊₁ = 0.
        push_off:
          type: number
          format: double
          description: P = 0.
        rise:
          type:
          - number
          - 'null'
          format: double
          description: 'On terrain: the rise of the step, 2 sin θ sin δ.'
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - measured_speed_mps
          - step_length_m
          - push_off_ns
          - next_speed_mps
          - first_half_time_s
          - push_off_work_j
          - collision_loss_j
          properties:
            collision_loss_j:
              type: number
              description: In J.
            first_half_time_s:
              type: number
              description: In s.
            ground_force_n:
              type: object
              description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
              required:
              - midstance_n
              - before_heel_strike_n
              - after_heel_strike_n
              properties:
                after_heel_strike_n:
                  type: number
                  description: In N.
                before_heel_strike_n:
                  type: number
                  description: In N.
                midstance_n:
                  type: number
                  description: In N.
            height_gain_j:
              type: number
              description: In J.
            measured_speed_mps:
              type: number
              description: In m/s.
            next_speed_mps:
              type: number
              description: In m/s.
            push_off_ns:
              type: number
              description: In N·s.
            push_off_work_j:
              type: number
              description: In J.
            rise_m:
              type: number
              description: In m.
            step_height_m:
              type: number
              description: In m.
            step_length_m:
              type: number
              description: In m.
        step_height:
          type:
          - number
          - 'null'
          format: double
          description: 'On terrain: h, as asked.'
        step_length:
          type: number
          format: double
          description: 'D = 2 sin θ cos δ: where to step, ahead of the stance foot (horizontally).'
    CaptureRequest:
      type: object
      description: '`POST /capture` body.'
      required:
      - speed
      properties:
        limits:
          oneOf:
          - $ref: '#/components/schemas/LimitsIn'
            description: Limits on the capture step (its push-off is 0).
          - type: 'null'
        speed:
          type: number
          format: double
          description: wᵢ, the mid-stance speed to bring to rest.
          example: 0.5
          maximum: 1000000
          exclusiveMinimum: 0
        step_height:
          type:
          - number
          - 'null'
          format: double
          description: |-
            How much higher the landing foot is than the stance foot, per ℓ (default 0: level):
            stopping on a step up or down.
          example: 0.05
          exclusiveMaximum: 2
          exclusiveMinimum: -2
        step_height_m:
          type:
          - number
          - 'null'
          format: double
          description: The step height in m (with `units`), instead of `step_height`.
        units:
          oneOf:
          - $ref: '#/components/schemas/UnitsIn'
            description: Units for the `si` object.
          - type: 'null'
      additionalProperties: false
    CaptureSampleOut:
      type: object
      description: One sampled speed of Fig 6.
      required:
      - measured_speed
      properties:
        half_angle:
          type:
          - number
          - 'null'
          format: double
          description: θ of the capture step, rad; null where none exists.
        measured_speed:
          type: number
          format: double
          description: wᵢ.
        step_length:
          type:
          - number
          - 'null'
          format: double
          description: D = 2 sin θ; null where none exists.
    Compare:
      type: string
      description: A plan to set beside an N-step plan.
      enum:
      - reactive
    ControlOut:
      oneOf:
      - $ref: '#/components/schemas/StepOut'
        description: For `measured_speed`.
      - $ref: '#/components/schemas/BatchOut'
        description: For `measured_speeds`.
      description: 'A `POST /control` answer: one step, or a batch.'
    ControlRequest:
      allOf:
      - type: object
        description: '`POST /control` body: exactly one of `measured_speed` and `measured_speeds`.'
        required:
        - nominal
        properties:
          limits:
            oneOf:
            - $ref: '#/components/schemas/LimitsIn'
              description: Actuator and safety limits, for every strategy.
            - type: 'null'
          measured_speed:
            type:
            - number
            - 'null'
            format: double
            description: wᵢ, the mid-stance speed measured now.
            example: 0.3
            maximum: 1000000
            exclusiveMinimum: 0
          measured_speeds:
            type:
            - array
            - 'null'
            items:
              type: number
              format: double
            description: |-
              A batch of measured speeds: one answer or one problem each, in order (at most 1024 by
              default: `--max-batch`).
            maxItems: 1024
            minItems: 1
          nominal:
            $ref: '#/components/schemas/GaitIn'
            description: The nominal gait the controller works around (its w₀ is the default target).
          objective:
            $ref: '#/components/schemas/Objective'
            description: |-
              For `optimal`: what to minimise (default `nearest_nominal`); the other strategies have
              nothing to choose and take no notice of it.
          step_height:
            type:
            - number
            - 'null'
            format: double
            description: |-
              How much higher the landing foot is than the stance foot for the step asked about, per
              ℓ (default 0: level; negative a step down): a curb ahead.
            example: 0.075
            exclusiveMaximum: 2
            exclusiveMinimum: -2
          step_height_m:
            type:
            - number
            - 'null'
            format: double
            description: The step height in m (with `units`), instead of `step_height`.
          strategy:
            $ref: '#/components/schemas/Strategy'
            description: The controller (default `switching`).
          target_speed:
            type:
            - number
            - 'null'
            format: double
            description: 'w*, the speed to reach at the next mid-stance (default: the nominal w₀); at least 1e-6.'
            maximum: 1000000
            minimum: 1e-6
          units:
            oneOf:
            - $ref: '#/components/schemas/UnitsIn'
              description: Units for the nominal `human_speed_mps` and the `si` objects.
            - type: 'null'
        additionalProperties: false
      - oneOf:
        - type: object
          required:
          - measured_speed
          properties:
            measured_speed:
              type: number
        - type: object
          required:
          - measured_speeds
          properties:
            measured_speeds:
              type: array
              items:
                type: number
    ControllerSampleOut:
      type: object
      description: One measured speed of Fig 3.
      required:
      - measured_speed
      properties:
        half_angle:
          type:
          - number
          - 'null'
          format: double
          description: Step-length control's θ (P = P₀), rad; null where it has no answer.
        measured_speed:
          type: number
          format: double
          description: wᵢ.
        push_off:
          type:
          - number
          - 'null'
          format: double
          description: Push-off control's P (θ = θ₀); null where it has no answer.
        switching:
          oneOf:
          - $ref: '#/components/schemas/Strategy'
            description: The controller the switching controller uses; null where it has no answer.
          - type: 'null'
    ControllersOut:
      type: object
      description: |-
        Fig 3: push-off control's P and step-length control's θ against the measured speed wᵢ,
        and where each controller, and the switching controller, answers.
      required:
      - nominal
      - target_speed
      - min_speed
      - max_speed
      - samples
      - push_off_control
      - step_length_control
      - switching
      properties:
        max_speed:
          type: number
          format: double
          description: The wᵢ axis, to.
        min_speed:
          type: number
          format: double
          description: The wᵢ axis, from.
        nominal:
          $ref: '#/components/schemas/GaitOut'
          description: The gait controlled around.
        push_off_control:
          $ref: '#/components/schemas/CoverageOut'
          description: Push-off control (§5.3.1).
        samples:
          type: array
          items:
            $ref: '#/components/schemas/ControllerSampleOut'
          description: Each sampled wᵢ.
        slope:
          type:
          - number
          - 'null'
          format: double
          description: 'On a slope: γ, rad (every step on it).'
        step_height:
          type:
          - number
          - 'null'
          format: double
          description: 'With a step ahead: its height, per ℓ (every step onto it).'
        step_length_control:
          $ref: '#/components/schemas/CoverageOut'
          description: Step-length control (§5.3.2).
        switching:
          $ref: '#/components/schemas/CoverageOut'
          description: 'The switching controller (§5.3.3): push-off control below w₀, step-length at or above.'
        target_speed:
          type: number
          format: double
          description: w* = w₀, the speed every step aims at.
    CoverageOut:
      type: object
      description: Where a controller answers on the axis.
      required:
      - answers
      - no_answer
      - edges
      properties:
        answers:
          type: array
          items:
            $ref: '#/components/schemas/SpeedIntervalOut'
          description: The speeds where it answers (`POST /control` gives a step).
        edges:
          type: array
          items:
            $ref: '#/components/schemas/EdgeOut'
          description: The edges between the two, computed from the model (bracketed roots).
        no_answer:
          type: array
          items:
            $ref: '#/components/schemas/SpeedIntervalOut'
          description: The speeds where it has none (`POST /control` answers 422).
    DisturbanceIn:
      type: object
      description: A push at mid-stance.
      required:
      - step
      - delta_speed
      properties:
        delta_speed:
          type: number
          format: double
          description: The change of the mid-stance speed, in [-1e6, 1e6].
          example: 0.15
          maximum: 1000000
          minimum: -1000000
        step:
          type: integer
          format: int32
          description: The step at whose mid-stance it acts (from 0; below `step_count`; one push a step).
          maximum: 9999
          minimum: 0
      additionalProperties: false
    EdgeOut:
      type: object
      description: A speed where a controller starts or stops answering.
      required:
      - speed
      - reason
      properties:
        reason:
          $ref: '#/components/schemas/Reason'
          description: What `POST /control` answers just beyond it, on the side without an answer.
        speed:
          type: number
          format: double
          description: wᵢ at the edge.
        value:
          type:
          - number
          - 'null'
          format: double
          description: |-
            The controller's output at the edge, a hair (1e-10 relative) inside the side with an
            answer: P for push-off control, θ for step-length control (for the switching controller,
            that of the controller it uses there).
    EnergyOut:
      type: object
      description: The energy books of a step, per M g ℓ.
      required:
      - push_off_work
      - collision_loss
      - cost_of_transport
      properties:
        collision_loss:
          type: number
          format: double
          description: C = ½(v⁻² + P² − v⁺²), lost at heel-strike.
        cost_of_transport:
          type: number
          format: double
          description: 'Wₚ / D: positive work per weight per (horizontal) distance.'
        height_gain:
          type:
          - number
          - 'null'
          format: double
          description: |-
            On terrain: the potential energy gained, cos(θ − δ) − cos(θ + δ) = h, so that
            ½(wᵢ₊₁² − wᵢ²) = push_off_work − collision_loss − height_gain.
        push_off_work:
          type: number
          format: double
          description: Wₚ = P²/2, the push-off work.
    FallOut:
      type: object
      description: Where and why a simulated walker fell.
      required:
      - step
      - delta_speed
      - measured_speed
      - reason
      - detail
      properties:
        delta_speed:
          type: number
          format: double
          description: The disturbance applied at that mid-stance (0 when none).
        detail:
          type: string
          description: Why, in words.
        failed_margins:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/Margin'
          description: The margins that were too small (empty when the fall is not about a margin).
        ground_force:
          oneOf:
          - $ref: '#/components/schemas/GroundForceOut'
            description: The margins of the step tried, when one was.
          - type: 'null'
        measured_speed:
          type: number
          format: double
          description: The mid-stance speed the controller faced there, the disturbance included.
        reason:
          $ref: '#/components/schemas/Reason'
          description: Why.
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - delta_speed_mps
          - measured_speed_mps
          properties:
            delta_speed_mps:
              type: number
              description: In m/s.
            ground_force_n:
              type: object
              description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
              required:
              - midstance_n
              - before_heel_strike_n
              - after_heel_strike_n
              properties:
                after_heel_strike_n:
                  type: number
                  description: In N.
                before_heel_strike_n:
                  type: number
                  description: In N.
                midstance_n:
                  type: number
                  description: In N.
            measured_speed_mps:
              type: number
              description: In m/s.
            step_height_m:
              type: number
              description: In m.
        step:
          type: integer
          description: The step at whose mid-stance no feasible step existed.
          minimum: 0
        step_height:
          type:
          - number
          - 'null'
          format: double
          description: 'On terrain: the height of the step it could not take.'
    FeasibleRegionOut:
      type: object
      description: |-
        Fig 4: the feasible steady gaits `0 < θ₀ < arccos((w₀² + 2)/3)`, `0 < w₀ < 1` (the
        corrected Eqn 14), and the nominal gait in it.
      required:
      - nominal
      - min_speed
      - max_speed
      - boundary
      properties:
        boundary:
          type: array
          items:
            $ref: '#/components/schemas/GaitPointOut'
          description: The boundary θ₀(w₀) at each sampled w₀; the feasible gaits lie below it.
        lower:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/GaitPointOut'
          description: |-
            On a slope: the lower boundary at each sampled w₀ (the shortest steady step: downhill a
            short step brakes, uphill it cannot push hard enough); the feasible gaits lie between.
        max_speed:
          type: number
          format: double
          description: The w₀ axis, to.
        min_speed:
          type: number
          format: double
          description: The w₀ axis, from.
        nominal:
          $ref: '#/components/schemas/GaitOut'
          description: 'The gait marked (the paper''s: human walking, §5.1).'
        slope:
          type:
          - number
          - 'null'
          format: double
          description: 'On a slope: γ, rad.'
    FieldError:
      type: object
      description: |-
        One invalid part of a request: where (a JSON pointer into the body, or a query parameter
        as `/name`) and what is wrong.
      required:
      - pointer
      - detail
      properties:
        detail:
          type: string
          description: What is wrong and what is expected.
        pointer:
          type: string
          description: JSON pointer (RFC 6901) to the offending value; `""` for the whole body.
    GaitIn:
      type: object
      description: |-
        A steady gait, named by exactly two independent quantities: at most one of
        `half_angle`, `interleg_angle`, `step_length`, and one or two of `midstance_speed`,
        `push_off`, `speed`, `step_time`. Or `human_speed_mps` alone. (A key given as null
        counts as absent.) The server checks the rule and answers 422 for any other choice.
        `slope` puts the gait on a uniform slope (with either way of naming it).
      properties:
        half_angle:
          type:
          - number
          - 'null'
          format: double
          description: θ₀, half the inter-leg angle at heel-strike, rad.
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
        human_speed_mps:
          type:
          - number
          - 'null'
          format: double
          description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
        interleg_angle:
          type:
          - number
          - 'null'
          format: double
          description: 2θ₀, the inter-leg angle at heel-strike, rad.
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
        midstance_speed:
          type:
          - number
          - 'null'
          format: double
          description: w₀, the stance-leg angular speed at mid-stance.
          maximum: 1000000
          exclusiveMinimum: 0
        push_off:
          type:
          - number
          - 'null'
          format: double
          description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
          maximum: 1000000
          minimum: 0
        slope:
          type:
          - number
          - 'null'
          format: double
          description: |-
            The uniform slope the gait walks, rad, uphill positive (default 0: level). With
            it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
        speed:
          type:
          - number
          - 'null'
          format: double
          description: V₀ = D₀/T₀, the average forward speed.
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
        step_length:
          type:
          - number
          - 'null'
          format: double
          description: D₀ = 2 sin θ₀, the step length (leg lengths).
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
        step_time:
          type:
          - number
          - 'null'
          format: double
          description: T₀, the step time.
          maximum: 1000000
          exclusiveMinimum: 0
      additionalProperties: false
    GaitOut:
      type: object
      description: 'A steady gait: all its quantities, energy and margins.'
      required:
      - half_angle
      - interleg_angle
      - step_length
      - midstance_speed
      - push_off
      - speed
      - step_time
      - energy
      - ground_force
      properties:
        energy:
          $ref: '#/components/schemas/EnergyOut'
          description: |-
            The energy per step (collision loss = push-off work on level ground; on a slope
            push-off work = collision loss + height gain).
        ground_force:
          $ref: '#/components/schemas/GroundForceOut'
          description: The margins (before and after heel-strike are equal in a steady gait).
        half_angle:
          type: number
          format: double
          description: θ₀, rad.
        interleg_angle:
          type: number
          format: double
          description: 2θ₀, rad.
        midstance_speed:
          type: number
          format: double
          description: w₀.
        push_off:
          type: number
          format: double
          description: P₀ = tan θ₀ √(w₀² + 4 sin²(θ₀/2)) (Eqn 13).
        rise:
          type:
          - number
          - 'null'
          format: double
          description: 'On a slope: the rise of each step, 2 sin θ₀ sin γ.'
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - leg_length_m
          - gravity_mps2
          - mass_kg
          - step_length_m
          - midstance_speed_mps
          - push_off_ns
          - speed_mps
          - step_time_s
          - push_off_work_j
          - collision_loss_j
          properties:
            collision_loss_j:
              type: number
              description: In J.
            gravity_mps2:
              type: number
              description: g used, m/s².
            ground_force_n:
              type: object
              description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
              required:
              - midstance_n
              - before_heel_strike_n
              - after_heel_strike_n
              properties:
                after_heel_strike_n:
                  type: number
                  description: In N.
                before_heel_strike_n:
                  type: number
                  description: In N.
                midstance_n:
                  type: number
                  description: In N.
            height_gain_j:
              type: number
              description: In J.
            leg_length_m:
              type: number
              description: ℓ used, m.
            mass_kg:
              type: number
              description: M used, kg.
            midstance_speed_mps:
              type: number
              description: In m/s.
            push_off_ns:
              type: number
              description: In N·s.
            push_off_work_j:
              type: number
              description: In J.
            rise_m:
              type: number
              description: In m.
            speed_mps:
              type: number
              description: In m/s.
            step_length_m:
              type: number
              description: In m.
            step_time_s:
              type: number
              description: In s.
        slope:
          type:
          - number
          - 'null'
          format: double
          description: 'On a slope (when `slope` was given): γ, rad, uphill positive.'
        speed:
          type: number
          format: double
          description: V₀ = D₀/T₀.
        step_length:
          type: number
          format: double
          description: 'D₀ = 2 sin θ₀ cos γ: the horizontal distance a step covers.'
        step_time:
          type: number
          format: double
          description: T₀ = T½(w₀, θ₀ − γ) + T½(w₀, θ₀ + γ) (2 T½(w₀, θ₀) on level ground).
    GaitPointOut:
      type: object
      description: A point of Fig 4's boundary.
      required:
      - midstance_speed
      - half_angle
      properties:
        half_angle:
          type: number
          format: double
          description: θ₀ = arccos((w₀² + 2)/3), rad.
        midstance_speed:
          type: number
          format: double
          description: w₀.
    GaitRequest:
      type: object
      description: A steady gait (as `GaitIn`), with optional units.
      properties:
        half_angle:
          type:
          - number
          - 'null'
          format: double
          description: θ₀, half the inter-leg angle at heel-strike, rad.
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
        human_speed_mps:
          type:
          - number
          - 'null'
          format: double
          description: 'A human walking speed in m/s: the §5.1 gait (D₀ = 1.25 V₀^0.6), alone.'
          example: 1.3
          maximum: 1000000
          exclusiveMinimum: 0
        interleg_angle:
          type:
          - number
          - 'null'
          format: double
          description: 2θ₀, the inter-leg angle at heel-strike, rad.
          exclusiveMaximum: 3.141592653589793
          exclusiveMinimum: 0
        midstance_speed:
          type:
          - number
          - 'null'
          format: double
          description: w₀, the stance-leg angular speed at mid-stance.
          maximum: 1000000
          exclusiveMinimum: 0
        push_off:
          type:
          - number
          - 'null'
          format: double
          description: 'P₀, the push-off impulse (0 only down a slope: a passive gait).'
          maximum: 1000000
          minimum: 0
        slope:
          type:
          - number
          - 'null'
          format: double
          description: |-
            The uniform slope the gait walks, rad, uphill positive (default 0: level). With
            it `step_length` is the horizontal distance a step covers, 2 sin θ₀ cos γ.
          example: -0.05
          exclusiveMaximum: 0.8411
          exclusiveMinimum: -0.8411
        speed:
          type:
          - number
          - 'null'
          format: double
          description: V₀ = D₀/T₀, the average forward speed.
          example: 0.41
          maximum: 1000000
          exclusiveMinimum: 0
        step_length:
          type:
          - number
          - 'null'
          format: double
          description: D₀ = 2 sin θ₀, the step length (leg lengths).
          example: 0.73
          exclusiveMaximum: 2
          exclusiveMinimum: 0
        step_time:
          type:
          - number
          - 'null'
          format: double
          description: T₀, the step time.
          maximum: 1000000
          exclusiveMinimum: 0
        units:
          oneOf:
          - $ref: '#/components/schemas/UnitsIn'
            description: Units for `human_speed_mps` and for the `si` object of the answer.
          - type: 'null'
      additionalProperties: false
    GroundForceOut:
      type: object
      description: |-
        The ground-force margins F = cos φ − φ̇² (per M g), each where it is smallest on its arc.
        A step is feasible when all three are positive.
      required:
      - midstance
      - before_heel_strike
      - after_heel_strike
      properties:
        after_heel_strike:
          type: number
          format: double
          description: cos θ − v⁺², just after heel-strike (Eqn 7).
        before_heel_strike:
          type: number
          format: double
          description: cos θ − v⁻², just before heel-strike (Eqn 3).
        midstance:
          type: number
          format: double
          description: 1 − wᵢ², at mid-stance.
    Health:
      type: object
      description: A health answer.
      required:
      - status
      - version
      properties:
        status:
          type: string
          description: '`ok`, `ready` or `shutting_down`.'
        version:
          type: string
          description: The crate version.
    HorizonOut:
      allOf:
      - $ref: '#/components/schemas/HorizonPlanOut'
        description: 'The plan: its steps, books, residuals and optimality.'
      - type: object
        required:
        - horizon
        - objective
        - target_speed
        - final_speed
        properties:
          arrival_time:
            type:
            - number
            - 'null'
            format: double
            description: The arrival time asked for.
          distance:
            type:
            - number
            - 'null'
            format: double
            description: The distance asked for.
          final_speed:
            type: number
            format: double
            description: The speed after the last step.
          horizon:
            type: integer
            description: N.
            minimum: 0
          objective:
            $ref: '#/components/schemas/PlanObjective'
            description: 'What the plan minimises: `least_work` or `energy_time`.'
          reactive:
            oneOf:
            - $ref: '#/components/schemas/ReactiveOut'
              description: 'With `compare: reactive`: the plan of a walker that reacts to the terrain instead.'
            - type: 'null'
          si:
            type: object
            description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
            required:
            - target_speed_mps
            - final_speed_mps
            - cost_j
            properties:
              arrival_time_s:
                type: number
                description: In s.
              cost_j:
                type: number
                description: In J.
              distance_m:
                type: number
                description: In m.
              final_speed_mps:
                type: number
                description: In m/s.
              target_speed_mps:
                type: number
                description: In m/s.
          target_speed:
            type: number
            format: double
            description: The speed asked for after the last step.
          time_cost:
            type:
            - number
            - 'null'
            format: double
            description: The cost of a unit of time (`energy_time`).
      description: An N-step plan of least energy (`POST /control/plan` with `horizon`).
    HorizonPlanOut:
      type: object
      description: The steps of an N-step plan and how good it is.
      required:
      - steps
      - totals
      - cost
      - residuals
      - optimality
      - multipliers
      properties:
        cost:
          type: number
          format: double
          description: 'The objective''s value: Σ P²/2, plus `time_cost` · Σ T for `energy_time`.'
        multipliers:
          $ref: '#/components/schemas/MultipliersOut'
          description: The Lagrange multipliers of the time and distance constraints.
        optimality:
          $ref: '#/components/schemas/OptimalityOut'
          description: How close the plan is to optimal.
        residuals:
          $ref: '#/components/schemas/ResidualsOut'
          description: How far the plan is from what was asked.
        steps:
          type: array
          items:
            $ref: '#/components/schemas/StepOut'
          description: |-
            The N steps, chained: each starts at the speed the one before reached. The first is
            what to do now (receding horizon: do it, measure, plan again).
        totals:
          $ref: '#/components/schemas/TotalsOut'
          description: Sums over the steps (`height_gain` included).
    IntervalOut:
      type: object
      description: An interval of half-angles that reach the target, with the push-off range over it.
      required:
      - min_half_angle
      - max_half_angle
      - min_push_off
      - max_push_off
      properties:
        max_half_angle:
          type: number
          format: double
          description: Largest θ, rad.
        max_push_off:
          type: number
          format: double
          description: |-
            Largest push-off over the interval (at most 1e6, the model's range: P grows without
            bound as θ → 0 when speeding up).
        min_half_angle:
          type: number
          format: double
          description: Smallest θ, rad (at least 1e-12, the shortest step the model allows).
        min_push_off:
          type: number
          format: double
          description: Least push-off over the interval.
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - min_push_off_ns
          - max_push_off_ns
          properties:
            max_push_off_ns:
              type: number
              description: In N·s.
            min_push_off_ns:
              type: number
              description: In N·s.
    LimitsIn:
      type: object
      description: Actuator and safety limits; each optional. They apply to every controller.
      properties:
        max_half_angle:
          type:
          - number
          - 'null'
          format: double
          description: The largest half-angle θ of a step, rad.
          example: 0.6
          exclusiveMaximum: 1.5707963267948966
          exclusiveMinimum: 0
        max_push_off:
          type:
          - number
          - 'null'
          format: double
          description: The largest push-off impulse P the ankle can give.
          example: 0.4
          minimum: 0
        min_ground_force:
          type:
          - number
          - 'null'
          format: double
          description: |-
            The least ground-force margin (per M g) every step must keep: a reserve against take-off.
            Without it the optimal controller's step may keep a margin of only 1e-9 (the model's
            floor), where its optimum lies.
          example: 0.05
          minimum: 0
          exclusiveMaximum: 1
        min_half_angle:
          type:
          - number
          - 'null'
          format: double
          description: The smallest half-angle θ of a step, rad.
          example: 0.1
          minimum: 0
          exclusiveMaximum: 1.5707963267948966
      additionalProperties: false
    Margin:
      type: string
      description: A ground-force margin, as named in a `ground_force` object.
      enum:
      - midstance
      - before_heel_strike
      - after_heel_strike
    MultipliersOut:
      type: object
      description: |-
        The multipliers of L = J + λ(Σ T − arrival_time) + μ(Σ D − distance): the cost of a unit
        less time is λ, of a unit more distance −μ.
      properties:
        distance:
          type:
          - number
          - 'null'
          format: double
          description: μ, with a distance and the step length free.
        time:
          type:
          - number
          - 'null'
          format: double
          description: λ, with an arrival time.
    Objective:
      type: string
      description: 'What the optimal controller minimises: `nearest_nominal`, the least change from the nominal step ((θ − θ₀)/θ₀)² + ((P − P₀)/P₀)²; `least_work`, the least push-off work P²/2 (favours short steps: bound them with `min_half_angle`).'
      enum:
      - nearest_nominal
      - least_work
    OptimalityOut:
      type: object
      description: |-
        How close a plan is to the optimum (the global search on a grid, then Newton on the
        optimality conditions).
      required:
      - grid_points
      - grid_spacing
      - kkt_residual
      - kkt_tolerance
      - newton_iterations
      - active_constraints
      properties:
        active_constraints:
          type: integer
          description: |-
            Step constraints active at the answer (a push-off or half-angle on its bound, a margin at
            its minimum).
          minimum: 0
        grid_points:
          type: integer
          description: Speeds per intermediate step of the global search (dynamic programming).
          minimum: 0
        grid_spacing:
          type: number
          format: double
          description: 'Their largest spacing: the global search''s resolution in speed.'
        kkt_residual:
          type: number
          format: double
          description: The largest residual of the optimality (KKT) conditions at the answer.
        kkt_tolerance:
          type: number
          format: double
          description: |-
            The tolerance the residual met: 1e-12, or 1e-9 where rounding stopped Newton improving
            before 1e-12 (a plan above 1e-9 is refused).
        newton_iterations:
          type: integer
          description: Newton iterations taken.
          minimum: 0
    OtherRootOut:
      type: object
      description: Another root of step-length control, not chosen.
      required:
      - half_angle
      - interleg_angle
      - feasible
      properties:
        feasible:
          type: boolean
          description: Whether that step is feasible within the limits.
        half_angle:
          type: number
          format: double
          description: Its half-angle θ, rad.
        interleg_angle:
          type: number
          format: double
          description: Its inter-leg angle 2θ, rad.
        reason:
          oneOf:
          - $ref: '#/components/schemas/Reason'
            description: Why not, when it is not.
          - type: 'null'
    PlanAnswer:
      oneOf:
      - $ref: '#/components/schemas/HorizonOut'
        description: With `horizon`.
      - $ref: '#/components/schemas/PlanOut'
        description: Without.
      description: |-
        What `POST /control/plan` answers: an N-step plan with `horizon`, the fewest steps without.
        (For the spec; a client knows which it asked for and reads that type.)
    PlanObjective:
      type: string
      description: |-
        What a plan minimises: one word for both kinds of plan. Without `horizon` each step is
        chosen by the optimal controller with `nearest_nominal` (the default) or `least_work`
        ([`Objective`]); with `horizon` the whole plan minimises `least_work` (the default, Σ P²/2)
        or `energy_time` (Σ P²/2 + `time_cost` · Σ T) ([`HorizonObjective`]).
      enum:
      - nearest_nominal
      - least_work
      - energy_time
    PlanOut:
      type: object
      description: A multi-step recovery plan.
      required:
      - reached
      - target_speed
      - final_speed
      - steps
      - totals
      properties:
        detail:
          type:
          - string
          - 'null'
          description: Why, in words.
        final_speed:
          type: number
          format: double
          description: 'The speed after the last step: the target when reached, else the closest approach.'
        reached:
          type: boolean
          description: Whether the last step lands on the target.
        reason:
          oneOf:
          - $ref: '#/components/schemas/Reason'
            description: Why the target is not reached, when it is not.
          - type: 'null'
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - target_speed_mps
          - final_speed_mps
          properties:
            final_speed_mps:
              type: number
              description: In m/s.
            target_speed_mps:
              type: number
              description: In m/s.
        steps:
          type: array
          items:
            $ref: '#/components/schemas/StepOut'
          description: The steps, in order (the fewest that reach the target; each feasible).
        target_speed:
          type: number
          format: double
          description: The target speed.
        totals:
          $ref: '#/components/schemas/TotalsOut'
          description: Sums over the steps.
    PlanRequest:
      type: object
      description: '`POST /control/plan` body.'
      required:
      - nominal
      - measured_speed
      properties:
        arrival_time:
          type:
          - number
          - 'null'
          format: double
          description: 'With `horizon`: the sum of the N step times, to arrive on time.'
          maximum: 1000000
          exclusiveMinimum: 0
        arrival_time_s:
          type:
          - number
          - 'null'
          format: double
          description: '`arrival_time` in s (with `units`), instead of it.'
          maximum: 1000000
          exclusiveMinimum: 0
        compare:
          oneOf:
          - $ref: '#/components/schemas/Compare'
            description: |-
              With `horizon`: also plan as a walker that reacts instead of anticipating, and answer
              both (`reactive`).
          - type: 'null'
        distance:
          type:
          - number
          - 'null'
          format: double
          description: |-
            With `horizon`: the sum of the N horizontal step lengths. Required when the step length
            is free (`min_half_angle` below `max_half_angle`) and `min_half_angle` is not above 0:
            least work alone drifts to ever shorter steps.
          maximum: 1000000
          exclusiveMinimum: 0
        distance_m:
          type:
          - number
          - 'null'
          format: double
          description: '`distance` in m (with `units`), instead of it.'
          maximum: 1000000
          exclusiveMinimum: 0
        horizon:
          type:
          - integer
          - 'null'
          format: int32
          description: |-
            Plan exactly this many steps for the least energy (at most 200), instead of the fewest
            steps. `terrain` then has at most `horizon` entries.
          example: 15
          maximum: 200
          minimum: 1
        limits:
          oneOf:
          - $ref: '#/components/schemas/LimitsIn'
            description: Limits on every step.
          - type: 'null'
        max_steps:
          type:
          - integer
          - 'null'
          format: int32
          description: The most steps the plan may take (default 10). Not with `horizon`.
          example: 10
          maximum: 1000
          minimum: 1
        measured_speed:
          type: number
          format: double
          description: wᵢ, the mid-stance speed now.
          example: 0.9
          maximum: 1000000
          exclusiveMinimum: 0
        nominal:
          $ref: '#/components/schemas/GaitIn'
          description: The nominal gait (its w₀ is the default target).
        objective:
          oneOf:
          - $ref: '#/components/schemas/PlanObjective'
            description: |-
              What the plan minimises: without `horizon`, how each step is chosen (`nearest_nominal`,
              the default, or `least_work`); with it, `least_work` (the default, Σ P²/2) or
              `energy_time` (Σ P²/2 + `time_cost` · Σ T).
          - type: 'null'
        target_speed:
          type:
          - number
          - 'null'
          format: double
          description: 'The speed to reach (default: the nominal w₀); at least 1e-6.'
          maximum: 1000000
          minimum: 1e-6
        terrain:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: |-
            The step heights of the coming steps, per ℓ (step k lands `terrain[k]` above its stance
            foot; level past the list).
          maxItems: 1000
        terrain_m:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: The step heights in m (with `units`), instead of `terrain`.
          maxItems: 1000
        time_cost:
          type:
          - number
          - 'null'
          format: double
          description: |-
            With `objective: energy_time`: the cost of a unit of time, in units of M g ℓ per
            √(ℓ/g) (required there, nowhere else).
          maximum: 1000000
          minimum: 0
        units:
          oneOf:
          - $ref: '#/components/schemas/UnitsIn'
            description: Units for the nominal `human_speed_mps` and the `si` objects.
          - type: 'null'
      additionalProperties: false
    Problem:
      type: object
      description: 'An RFC 9457 problem-details body: the answer of every error.'
      required:
      - type
      - title
      - status
      - detail
      properties:
        attempt:
          oneOf:
          - $ref: '#/components/schemas/AttemptOut'
            description: 'A physical failure: the controls of the step tried, when one was.'
          - type: 'null'
        detail:
          type: string
          description: What went wrong in this request.
        errors:
          type: array
          items:
            $ref: '#/components/schemas/FieldError'
          description: 'Invalid input: each offending value (400 and 422 for invalid requests).'
        failed_margins:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/Margin'
          description: |-
            A physical failure: the margins that were too small; empty when the failure is not
            about a margin (no step could be tried: an unreachable speed, a walker at rest).
        ground_force:
          oneOf:
          - $ref: '#/components/schemas/GroundForceOut'
            description: 'A physical failure: the margins of the step tried, when one was.'
          - type: 'null'
        reason:
          oneOf:
          - $ref: '#/components/schemas/Reason'
            description: 'A physical failure: why no answer exists.'
          - type: 'null'
        status:
          type: integer
          format: int32
          description: The HTTP status code.
          minimum: 0
        title:
          type: string
          description: A short summary of the kind of problem.
        type:
          type: string
          description: A URI reference naming the kind of problem; `/problems/{name}` documents it.
    ReachabilityOut:
      type: object
      description: Whether one step takes the walker from one mid-stance speed to another.
      required:
      - from_speed
      - to_speed
      - reachable
      - half_angle_intervals
      properties:
        choice:
          oneOf:
          - $ref: '#/components/schemas/StepOut'
            description: 'The recommended step: the least push-off work; null when unreachable.'
          - type: 'null'
        detail:
          type:
          - string
          - 'null'
          description: Why not, in words, when unreachable.
        from_speed:
          type: number
          format: double
          description: wᵢ.
        half_angle_intervals:
          type: array
          items:
            $ref: '#/components/schemas/IntervalOut'
          description: The half-angles that work (at most two intervals), each with its push-off range.
        reachable:
          type: boolean
          description: Whether some step (θ, P) within the limits works.
        reason:
          oneOf:
          - $ref: '#/components/schemas/Reason'
            description: Why not, when unreachable.
          - type: 'null'
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - from_speed_mps
          - to_speed_mps
          properties:
            from_speed_mps:
              type: number
              description: In m/s.
            to_speed_mps:
              type: number
              description: In m/s.
        to_speed:
          type: number
          format: double
          description: wᵢ₊₁.
    ReachabilityRequest:
      type: object
      description: '`POST /reachability` body.'
      required:
      - from_speed
      - to_speed
      properties:
        from_speed:
          type: number
          format: double
          description: wᵢ, the mid-stance speed now.
          example: 0.3
          maximum: 1000000
          exclusiveMinimum: 0
        limits:
          oneOf:
          - $ref: '#/components/schemas/LimitsIn'
            description: Actuator and safety limits.
          - type: 'null'
        step_height:
          type:
          - number
          - 'null'
          format: double
          description: 'How much higher the landing foot is than the stance foot, per ℓ (default 0: level).'
          example: 0.05
          exclusiveMaximum: 2
          exclusiveMinimum: -2
        step_height_m:
          type:
          - number
          - 'null'
          format: double
          description: The step height in m (with `units`), instead of `step_height`.
        to_speed:
          type: number
          format: double
          description: wᵢ₊₁, the mid-stance speed wanted at the next step (at least 1e-6).
          example: 0.5
          maximum: 1000000
          minimum: 1e-6
        units:
          oneOf:
          - $ref: '#/components/schemas/UnitsIn'
            description: Units for the `si` objects of the answer, its intervals and its recommended step.
          - type: 'null'
      additionalProperties: false
    ReactiveOut:
      allOf:
      - $ref: '#/components/schemas/HorizonPlanOut'
        description: Its plan.
      - type: object
        required:
        - nominal_steps
        - extra_cost
        properties:
          extra_cost:
            type: number
            format: double
            description: 'Its cost minus the anticipating plan''s: what not looking ahead costs.'
          nominal_steps:
            type: integer
            description: The steps taken with the nominal controls (through the first step that is not level).
            minimum: 0
      description: |-
        A walker that reacts: the nominal controls through the first step that is not level, then
        the optimal plan over what is left.
    Reason:
      type: string
      description: Why a well-formed request has no physical answer.
      enum:
      - negative_push_off
      - falls_back
      - takeoff_before_heel_strike
      - takeoff_after_heel_strike
      - at_rest
      - outside_limits
      - no_solution
      - step_too_steep
      - arrival_time_unreachable
      - distance_unreachable
      - target_unreachable
    Recovery:
      type: string
      description: 'What a simulated walker does when its controller has no one-step answer: `none`, the walk ends (`fell`); `plan`, it re-plans every step (the fewest steps, up to 10) and takes the plan''s first step.'
      enum:
      - none
      - plan
    ResidualsOut:
      type: object
      description: The plan's values minus the request's.
      required:
      - final_speed
      properties:
        distance:
          type:
          - number
          - 'null'
          format: double
          description: Σ D − `distance`, when one was asked for.
        final_speed:
          type: number
          format: double
          description: The last step's `next_speed` minus `target_speed`.
        time:
          type:
          - number
          - 'null'
          format: double
          description: Σ T − `arrival_time`, when one was asked for.
    SimStepOut:
      allOf:
      - $ref: '#/components/schemas/StepOut'
        description: The step (its `si` has this step's quantities and `delta_speed_mps`).
      - type: object
        required:
        - step
        - delta_speed
        - planned
        properties:
          delta_speed:
            type: number
            format: double
            description: The disturbance applied at its mid-stance (0 when none); `measured_speed` includes it.
          planned:
            type: boolean
            description: |-
              Whether the step came from a plan: a recovery plan, or every step with `strategy: plan`
              (its `strategy_used` is then `optimal`, and its `target_speed` the speed the plan's
              first step reaches).
          step:
            type: integer
            description: The step's index, from 0.
            minimum: 0
      description: 'One simulated step: a full step answer, its index and the push at its mid-stance.'
    SimulateOut:
      type: object
      description: A simulated walk.
      required:
      - steps
      - totals
      properties:
        fell:
          oneOf:
          - $ref: '#/components/schemas/FallOut'
            description: Null when every step was taken; else where and why the walker fell.
          - type: 'null'
        steps:
          type: array
          items:
            $ref: '#/components/schemas/SimStepOut'
          description: The steps taken.
        totals:
          $ref: '#/components/schemas/TotalsOut'
          description: Sums over the steps.
        trajectory:
          oneOf:
          - $ref: '#/components/schemas/TrajectoryOut'
            description: The hip's path, when asked for.
          - type: 'null'
    SimulateRequest:
      type: object
      description: '`POST /simulate` body.'
      required:
      - nominal
      - initial_speed
      - step_count
      properties:
        arrival_time:
          type:
          - number
          - 'null'
          format: double
          description: |-
            With `strategy: plan`: the walk's Σ T over all its steps (each plan gets the time left;
            `horizon` must then be at least `step_count`).
          maximum: 1000000
          exclusiveMinimum: 0
        arrival_time_s:
          type:
          - number
          - 'null'
          format: double
          description: '`arrival_time` in s (with `units`), instead of it.'
          maximum: 1000000
          exclusiveMinimum: 0
        distance:
          type:
          - number
          - 'null'
          format: double
          description: |-
            With `strategy: plan`: the walk's Σ D (horizontal) over all its steps, as
            `arrival_time`. Required when the step length is free and `min_half_angle` is not above
            0.
          maximum: 1000000
          exclusiveMinimum: 0
        distance_m:
          type:
          - number
          - 'null'
          format: double
          description: '`distance` in m (with `units`), instead of it.'
          maximum: 1000000
          exclusiveMinimum: 0
        disturbances:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/DisturbanceIn'
          description: Pushes at mid-stance, at most one a step.
          maxItems: 10000
        horizon:
          type:
          - integer
          - 'null'
          format: int32
          description: |-
            With `strategy: plan`, how many steps each plan looks ahead (1 to 200; fewer near the
            walk's end). Σ over the steps of min(`horizon`, steps left) is at most 20000.
          example: 15
          maximum: 200
          minimum: 1
        initial_speed:
          type: number
          format: double
          description: The mid-stance speed of step 0.
          example: 0.37
          maximum: 1000000
          exclusiveMinimum: 0
        limits:
          oneOf:
          - $ref: '#/components/schemas/LimitsIn'
            description: Limits on every step.
          - type: 'null'
        nominal:
          $ref: '#/components/schemas/GaitIn'
          description: The nominal gait; its w₀ is the target until a target change.
        objective:
          oneOf:
          - $ref: '#/components/schemas/PlanObjective'
            description: |-
              For `optimal` and for recovery plans, `nearest_nominal` (the default) or `least_work`;
              with `strategy: plan`, what every plan minimises: `least_work` (the default) or
              `energy_time` with `time_cost`, as in `/control/plan`.
          - type: 'null'
        recovery:
          $ref: '#/components/schemas/Recovery'
          description: |-
            What to do when the controller has no one-step answer (default `none`; not with
            `strategy: plan`, which plans every step).
        step_count:
          type: integer
          format: int32
          description: How many steps to walk (at most 10000 by default).
          example: 10
          maximum: 10000
          minimum: 0
        strategy:
          $ref: '#/components/schemas/WalkStrategy'
          description: |-
            The controller (default `switching`), or `plan`: at every step the first step of a new
            least-energy plan of `horizon` steps over the terrain ahead (receding horizon).
        target_changes:
          type:
          - array
          - 'null'
          items:
            $ref: '#/components/schemas/TargetChangeIn'
          description: Target changes (gait switches), at most one a step.
          maxItems: 10000
        terrain:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: |-
            The step heights of the walk's first steps, per ℓ (step k lands `terrain[k]` above its
            stance foot; level past the list; at most `step_count` entries). Each step's controller
            sees its own step's height.
          maxItems: 10000
        terrain_m:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: The step heights in m (with `units`), instead of `terrain`.
          maxItems: 10000
        time_cost:
          type:
          - number
          - 'null'
          format: double
          description: |-
            With `objective: energy_time`: the cost of a unit of time (required there, nowhere
            else).
          maximum: 1000000
          minimum: 0
        trajectory:
          oneOf:
          - $ref: '#/components/schemas/TrajectoryIn'
            description: Sample the hip's path every `dt`.
          - type: 'null'
        units:
          oneOf:
          - $ref: '#/components/schemas/UnitsIn'
            description: Units for the nominal `human_speed_mps` and the `si` objects.
          - type: 'null'
      additionalProperties: false
    SpeedIntervalOut:
      type: object
      description: A range of measured speeds.
      required:
      - min_speed
      - max_speed
      properties:
        max_speed:
          type: number
          format: double
          description: To.
        min_speed:
          type: number
          format: double
          description: From.
    SpeedPairOut:
      type: object
      description: A point (wᵢ, wᵢ₊₁) of Fig 5.
      required:
      - from_speed
      - to_speed
      properties:
        from_speed:
          type: number
          format: double
          description: wᵢ.
        to_speed:
          type: number
          format: double
          description: wᵢ₊₁.
    StepOut:
      type: object
      description: 'One step: its controls, where it lands, its length, time, speed, energy and margins.'
      required:
      - measured_speed
      - target_speed
      - half_angle
      - interleg_angle
      - push_off
      - next_speed
      - step_length
      - step_time
      - first_half_time
      - second_half_time
      - speed
      - energy
      - ground_force
      - strategy_used
      properties:
        energy:
          $ref: '#/components/schemas/EnergyOut'
          description: The energy books.
        first_half_time:
          type: number
          format: double
          description: 'T½(wᵢ, θ − δ): mid-stance to heel-strike, when to push off.'
        ground_force:
          $ref: '#/components/schemas/GroundForceOut'
          description: The margins.
        half_angle:
          type: number
          format: double
          description: 'θ, rad: where to place the swing foot.'
        interleg_angle:
          type: number
          format: double
          description: 2θ, rad.
        measured_speed:
          type: number
          format: double
          description: wᵢ, the mid-stance speed the step starts from.
        next_speed:
          type: number
          format: double
          description: wᵢ₊₁ from the step map (Eqn 9) with these controls.
        other_roots:
          type: array
          items:
            $ref: '#/components/schemas/OtherRootOut'
          description: 'Step-length control: the other roots, when there were more than one.'
        push_off:
          type: number
          format: double
          description: P, the push-off impulse just before heel-strike.
        rise:
          type:
          - number
          - 'null'
          format: double
          description: 'On terrain: the rise the step makes, 2 sin θ sin δ (h itself for a step height).'
        second_half_time:
          type: number
          format: double
          description: 'T½(wᵢ₊₁, θ + δ): heel-strike to the next mid-stance.'
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - measured_speed_mps
          - target_speed_mps
          - next_speed_mps
          - step_length_m
          - push_off_ns
          - step_time_s
          - first_half_time_s
          - second_half_time_s
          - speed_mps
          - push_off_work_j
          - collision_loss_j
          properties:
            collision_loss_j:
              type: number
              description: In J.
            first_half_time_s:
              type: number
              description: In s.
            ground_force_n:
              type: object
              description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
              required:
              - midstance_n
              - before_heel_strike_n
              - after_heel_strike_n
              properties:
                after_heel_strike_n:
                  type: number
                  description: In N.
                before_heel_strike_n:
                  type: number
                  description: In N.
                midstance_n:
                  type: number
                  description: In N.
            height_gain_j:
              type: number
              description: In J.
            measured_speed_mps:
              type: number
              description: In m/s.
            next_speed_mps:
              type: number
              description: In m/s.
            push_off_ns:
              type: number
              description: In N·s.
            push_off_work_j:
              type: number
              description: In J.
            rise_m:
              type: number
              description: In m.
            second_half_time_s:
              type: number
              description: In s.
            speed_mps:
              type: number
              description: In m/s.
            step_height_m:
              type: number
              description: In m.
            step_length_m:
              type: number
              description: In m.
            step_time_s:
              type: number
              description: In s.
            target_speed_mps:
              type: number
              description: In m/s.
        speed:
          type: number
          format: double
          description: V = D/T.
        step_height:
          type:
          - number
          - 'null'
          format: double
          description: |-
            On terrain: h, how much higher the landing foot is than the stance foot (per ℓ), as
            asked.
        step_length:
          type: number
          format: double
          description: 'D = 2 sin θ cos δ: the horizontal distance the step covers (2 sin θ on level ground).'
        step_time:
          type: number
          format: double
          description: T = T½(wᵢ, θ − δ) + T½(wᵢ₊₁, θ + δ) (δ = 0 on level ground).
        strategy_used:
          $ref: '#/components/schemas/Strategy'
          description: |-
            Which controller chose the step (`push_off`, `step_length` or `optimal`: the switching
            controller says which of the first two it used).
        target_speed:
          type: number
          format: double
          description: w*, the speed the step was chosen to reach.
    Strategy:
      type: string
      description: 'A one-step controller: `push_off` (θ = θ₀, P solved, §5.3.1), `step_length` (P = P₀, θ solved, §5.3.2), `switching` (push-off control below the target, step-length control at or above it, §5.3.3), `optimal` (both inputs free, chosen by `objective` within `limits`).'
      enum:
      - switching
      - push_off
      - step_length
      - optimal
    TableOut:
      type: object
      description: A control table.
      required:
      - target_speed
      - rows
      properties:
        rows:
          type: array
          items:
            $ref: '#/components/schemas/TableRow'
          description: The rows, by increasing measured speed.
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - target_speed_mps
          properties:
            target_speed_mps:
              type: number
              description: In m/s.
        target_speed:
          type: number
          format: double
          description: The speed every row aims at.
    TableRequest:
      type: object
      description: '`POST /control/table` body.'
      required:
      - nominal
      - from_speed
      - to_speed
      - count
      properties:
        count:
          type: integer
          format: int32
          description: Rows, evenly spaced from `from_speed` to `to_speed` (at most 10000 by default).
          example: 81
          maximum: 10000
          minimum: 1
        from_speed:
          type: number
          format: double
          description: The first measured speed of the grid.
          example: 0.1
          maximum: 1000000
          exclusiveMinimum: 0
        limits:
          oneOf:
          - $ref: '#/components/schemas/LimitsIn'
            description: Limits on every step.
          - type: 'null'
        nominal:
          $ref: '#/components/schemas/GaitIn'
          description: The nominal gait (its w₀ is the default target).
        objective:
          $ref: '#/components/schemas/Objective'
          description: For `optimal` (default `nearest_nominal`); the other strategies take no notice of it.
        step_height:
          type:
          - number
          - 'null'
          format: double
          description: 'One step height for every row, per ℓ (default 0: level): a robot''s table for a stair.'
          example: 0.15
          exclusiveMaximum: 2
          exclusiveMinimum: -2
        step_height_m:
          type:
          - number
          - 'null'
          format: double
          description: The step height in m (with `units`), instead of `step_height`.
        strategy:
          $ref: '#/components/schemas/Strategy'
          description: The controller (default `switching`).
        target_speed:
          type:
          - number
          - 'null'
          format: double
          description: 'The speed each row''s step aims at (default: the nominal w₀); at least 1e-6.'
          maximum: 1000000
          minimum: 1e-6
        to_speed:
          type: number
          format: double
          description: The last measured speed of the grid.
          example: 0.9
          maximum: 1000000
          exclusiveMinimum: 0
        units:
          oneOf:
          - $ref: '#/components/schemas/UnitsIn'
            description: Units for the nominal `human_speed_mps` and the `si` objects.
          - type: 'null'
      additionalProperties: false
    TableRow:
      type: object
      description: 'One row of a control table: the controls at one measured speed, or why there are none.'
      required:
      - measured_speed
      - ok
      properties:
        collision_loss:
          type:
          - number
          - 'null'
          format: double
          description: C.
        first_half_time:
          type:
          - number
          - 'null'
          format: double
          description: T½(wᵢ, θ), mid-stance to heel-strike.
        half_angle:
          type:
          - number
          - 'null'
          format: double
          description: θ, rad.
        height_gain:
          type:
          - number
          - 'null'
          format: double
          description: 'On terrain: the potential energy gained, h (null where the row has no step).'
        interleg_angle:
          type:
          - number
          - 'null'
          format: double
          description: 2θ, rad.
        measured_speed:
          type: number
          format: double
          description: wᵢ.
        min_ground_force:
          type:
          - number
          - 'null'
          format: double
          description: The least of the three ground-force margins.
        next_speed:
          type:
          - number
          - 'null'
          format: double
          description: wᵢ₊₁ from the step map.
        ok:
          type: boolean
          description: Whether the controller has a step here.
        push_off:
          type:
          - number
          - 'null'
          format: double
          description: P.
        push_off_work:
          type:
          - number
          - 'null'
          format: double
          description: Wₚ.
        reason:
          oneOf:
          - $ref: '#/components/schemas/Reason'
            description: Why there is no step, when there is none.
          - type: 'null'
        rise:
          type:
          - number
          - 'null'
          format: double
          description: 'On terrain: the rise of the row''s step (null where it has none).'
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - measured_speed_mps
          - push_off_ns
          - next_speed_mps
          - step_length_m
          - step_time_s
          - first_half_time_s
          - push_off_work_j
          - collision_loss_j
          - min_ground_force_n
          properties:
            collision_loss_j:
              type:
              - number
              - 'null'
              description: In J (null where the answer has none).
            first_half_time_s:
              type:
              - number
              - 'null'
              description: In s (null where the answer has none).
            measured_speed_mps:
              type: number
              description: In m/s.
            min_ground_force_n:
              type:
              - number
              - 'null'
              description: In N (null where the answer has none).
            next_speed_mps:
              type:
              - number
              - 'null'
              description: In m/s (null where the answer has none).
            push_off_ns:
              type:
              - number
              - 'null'
              description: In N·s (null where the answer has none).
            push_off_work_j:
              type:
              - number
              - 'null'
              description: In J (null where the answer has none).
            step_height_m:
              type: number
              description: In m.
            step_length_m:
              type:
              - number
              - 'null'
              description: In m (null where the answer has none).
            step_time_s:
              type:
              - number
              - 'null'
              description: In s (null where the answer has none).
        step_height:
          type:
          - number
          - 'null'
          format: double
          description: 'On terrain: the step height of every row, as asked (also where a row has no step).'
        step_length:
          type:
          - number
          - 'null'
          format: double
          description: D.
        step_time:
          type:
          - number
          - 'null'
          format: double
          description: T.
        strategy_used:
          oneOf:
          - $ref: '#/components/schemas/Strategy'
            description: The controller that chose the step.
          - type: 'null'
    TargetChangeIn:
      type: object
      description: A new target speed from a step on (a gait switch, §5.4).
      required:
      - step
      - target_speed
      properties:
        step:
          type: integer
          format: int32
          description: The first step that aims at the new target (below `step_count`; one change a step).
          maximum: 9999
          minimum: 0
        target_speed:
          type: number
          format: double
          description: The new target speed (at least 1e-6).
          example: 0.5
          maximum: 1000000
          minimum: 1e-6
      additionalProperties: false
    TotalsOut:
      type: object
      description: Sums over a sequence of steps.
      required:
      - step_count
      - time
      - distance
      - push_off_work
      - collision_loss
      - cost_of_transport
      - disturbance_work
      properties:
        collision_loss:
          type: number
          format: double
          description: Σ C, the collision losses.
        cost_of_transport:
          type: number
          format: double
          description: Σ Wₚ / Σ D.
        distance:
          type: number
          format: double
          description: Distance walked, Σ D.
        disturbance_work:
          type: number
          format: double
          description: |-
            Energy the disturbances added, Σ ½((wᵢ + Δw)² − wᵢ²) (simulations; 0 for plans). The books
            balance: ½(w_end² − w_start²) = push_off_work − collision_loss + disturbance_work, with
            w_end the last step's next speed, or the speed it fell from (the push there included).
        height_gain:
          type:
          - number
          - 'null'
          format: double
          description: 'On terrain: Σ h, the potential energy gained.'
        push_off_work:
          type: number
          format: double
          description: Σ Wₚ, the push-off work.
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - time_s
          - distance_m
          - push_off_work_j
          - collision_loss_j
          - disturbance_work_j
          properties:
            collision_loss_j:
              type: number
              description: In J.
            distance_m:
              type: number
              description: In m.
            disturbance_work_j:
              type: number
              description: In J.
            height_gain_j:
              type: number
              description: In J.
            push_off_work_j:
              type: number
              description: In J.
            time_s:
              type: number
              description: In s.
        step_count:
          type: integer
          description: Number of steps.
          minimum: 0
        time:
          type: number
          format: double
          description: Total time, Σ T.
    TrajectoryIn:
      type: object
      description: Whether to sample the hip's path, and how finely.
      required:
      - dt
      properties:
        dt:
          type: number
          format: double
          description: The sampling interval (non-dimensional time).
          example: 0.05
          maximum: 1000000
          exclusiveMinimum: 0
      additionalProperties: false
    TrajectoryOut:
      type: object
      description: The hip's path, sampled in time across the steps.
      required:
      - dt
      - t
      - x
      - y
      - step
      - feet
      properties:
        dt:
          type: number
          format: double
          description: The sampling interval.
        feet:
          type: array
          items:
            type: number
            format: double
          description: Where each stance foot stood, and the foot after the last heel-strike.
        foot_heights:
          type:
          - array
          - 'null'
          items:
            type: number
            format: double
          description: 'On terrain: the height of each foot of `feet` (the first at 0).'
        si:
          type: object
          description: 'SI values, when `units` were given: each key is the non-dimensional key with its unit''s suffix.'
          required:
          - dt_s
          - t_s
          - x_m
          - y_m
          - feet_m
          properties:
            dt_s:
              type: number
              description: In s.
            feet_m:
              type: array
              items:
                type: number
                description: In m.
            t_s:
              type: array
              items:
                type: number
                description: In s.
            x_m:
              type: array
              items:
                type: number
                description: In m.
            y_m:
              type: array
              items:
                type: number
                description: In m.
        step:
          type: array
          items:
            type: integer
            minimum: 0
          description: The step of each sample.
        t:
          type: array
          items:
            type: number
            format: double
          description: Time since the first mid-stance (the last sample is the walk's last mid-stance).
        x:
          type: array
          items:
            type: number
            format: double
          description: Hip position, forward (the first stance foot at 0).
        y:
          type: array
          items:
            type: number
            format: double
          description: Hip height (on a unit circle about the stance foot).
    UnitsIn:
      type: object
      description: |-
        Physical units. Give them to get an `si` object with SI values beside the
        non-dimensional ones; the human gait (`human_speed_mps`) also uses them.
      properties:
        gravity_mps2:
          type:
          - number
          - 'null'
          format: double
          description: Gravity g in m/s² (default 9.80665).
          example: 9.80665
          maximum: 1000000000000
          minimum: 1e-12
        leg_length_m:
          type:
          - number
          - 'null'
          format: double
          description: Leg length ℓ in m (default 1).
          example: 1.0
          maximum: 1000000000000
          minimum: 1e-12
        mass_kg:
          type:
          - number
          - 'null'
          format: double
          description: Mass M in kg (default 1).
          example: 70.0
          maximum: 1000000000000
          minimum: 1e-12
      additionalProperties: false
    WalkStrategy:
      type: string
      description: 'How a simulated walker chooses its steps: a one-step controller (the codes of `Strategy`), or `plan`, the first step of a new least-energy `horizon`-step plan at every step (receding horizon).'
      enum:
      - switching
      - push_off
      - step_length
      - optimal
      - plan
  responses:
    BadRequest:
      description: 'Malformed JSON (bad syntax, trailing data): the `errors` list points at where it broke.'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    HeaderFieldsTooLarge:
      description: The request's header fields are larger than 32 KiB together; the server closes the connection.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    NotAcceptable:
      description: The `Accept` header asks for a media type this resource does not offer.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Overloaded:
      description: 'Too many heavy requests in flight, or the request timed out: retry after `Retry-After` s.'
      headers:
        Retry-After:
          schema:
            type: integer
            minimum: 0
          description: Seconds to wait before retrying
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    PayloadTooLarge:
      description: The body is larger than the configured limit.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    RequestTimeout:
      description: 'The client did not send the whole body within the request time limit; the server closes the connection (`Connection: close`).'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Unprocessable:
      description: Invalid input (`errors` lists each offending value by JSON pointer), or a valid request with no physical answer (`reason`, with the margins of the step tried).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    UnsupportedMediaType:
      description: 'The body is not JSON (send `Content-Type: application/json`), or it is sent with a `Content-Encoding` other than `identity` (`/problems/unsupported-content-encoding`, with `Accept-Encoding: identity`): no content coding is decoded.'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    UriTooLong:
      description: The request target (path and query) is longer than 8 KiB; the server closes the connection.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
security: []
tags:
- name: gaits
  description: Steady (periodic) gaits
- name: control
  description: One-step control, reachability and capture; plans, tables and simulations over many steps
- name: figures
  description: The paper's Figs 3-6 as data (JSON, CSV) and as SVG, for its parameters or others
- name: operations
  description: Health, readiness, metrics, this document and the home page
