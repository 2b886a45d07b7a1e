openapi: 3.1.0
info:
  title: compass-gait
  description: 'Gait computations of a point-mass compass-gait walker controlled by ankle push-off and foot placement (Bhounsule): steady gaits, one-step control, reachability, capture point. Every number is non-dimensional (length / ℓ, time / √(ℓ/g), speed / √(gℓ), impulse / (M√(gℓ)), energy / (Mgℓ), force / (Mg)) unless its key ends in a unit; angles are in radians. Errors are RFC 9457 problem details.'
  license:
    name: MIT OR Apache-2.0
  version: 0.1.0
paths:
  /capture:
    post:
      tags:
      - control
      summary: 'The one-step capture point (Fig 6): where to step, without push-off, to stop upright.'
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
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
  /control:
    post:
      tags:
      - control
      summary: |-
        One-step (dead-beat) control: the foot placement and push-off that take the walker from
        the measured mid-stance speed to the target at the next mid-stance.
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
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
  /gait:
    post:
      tags:
      - gaits
      summary: The steady gait fixed by two quantities.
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
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
  /healthz:
    get:
      tags:
      - operations
      summary: 'Liveness: 200 while the process serves requests.'
      operationId: healthz
      responses:
        '200':
          description: Alive
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
  /metrics:
    get:
      tags:
      - operations
      summary: |-
        Prometheus metrics: request counts and latency histograms per route and status, solver
        failures by reason.
      operationId: metrics
      responses:
        '200':
          description: Prometheus text exposition format
          content:
            text/plain; version=0.0.4:
              schema:
                type: string
  /openapi.yaml:
    get:
      tags:
      - operations
      summary: The OpenAPI document, byte for byte the repository's `openapi.yaml`.
      operationId: openapi_yaml
      responses:
        '200':
          description: OpenAPI 3.1 document (a YAML mapping)
          content:
            application/yaml:
              schema:
                type: object
  /reachability:
    post:
      tags:
      - control
      summary: |-
        Whether one step takes wᵢ to wᵢ₊₁ (the one-step basin of Fig 5), which half-angles do it,
        and a recommended step.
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
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
  /readyz:
    get:
      tags:
      - operations
      summary: 'Readiness: 200 when the server takes new work, 503 once it is shutting down.'
      operationId: readyz
      responses:
        '200':
          description: Ready
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        '503':
          description: Shutting down
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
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
        si:
          oneOf:
          - $ref: '#/components/schemas/CaptureSi'
            description: SI values, when `units` were given.
          - type: 'null'
        step_length:
          type: number
          format: double
          description: 'D = 2 sin θ: where to step, ahead of the stance foot.'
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
        units:
          oneOf:
          - $ref: '#/components/schemas/UnitsIn'
            description: Units for the `si` object.
          - type: 'null'
      additionalProperties: false
    CaptureSi:
      type: object
      description: The capture step in SI units.
      required:
      - measured_speed_mps
      - step_length_m
      - first_half_time_s
      - collision_loss_j
      - ground_force_n
      properties:
        collision_loss_j:
          type: number
          format: double
          description: 'C, J: all the kinetic energy the step removes.'
        first_half_time_s:
          type: number
          format: double
          description: Mid-stance to heel-strike, s.
        ground_force_n:
          $ref: '#/components/schemas/GroundForceSi'
          description: The margins as leg forces.
        measured_speed_mps:
          type: number
          format: double
          description: Hip speed at mid-stance, m/s.
        step_length_m:
          type: number
          format: double
          description: D, m.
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
            description: 'A batch of measured speeds: one answer or one problem each, in order.'
            maxItems: 1024
            minItems: 1
          nominal:
            $ref: '#/components/schemas/GaitIn'
            description: The nominal gait the controller works around (its w₀ is the default target).
          objective:
            $ref: '#/components/schemas/ObjectiveIn'
            description: 'For `optimal`: what to minimise (default `nearest_nominal`).'
          strategy:
            $ref: '#/components/schemas/StrategyIn'
            description: The controller (default `switching`).
          target_speed:
            type:
            - number
            - 'null'
            format: double
            description: 'w*, the speed to reach at the next mid-stance (default: the nominal w₀).'
            maximum: 1000000
            exclusiveMinimum: 0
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
          description: 'Wₚ / D: positive work per weight per distance.'
        push_off_work:
          type: number
          format: double
          description: Wₚ = P²/2, the push-off work.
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
      allOf:
      - type: object
        description: |-
          A steady gait, named by exactly two independent quantities: at most one of
          `half_angle`, `interleg_angle`, `step_length`, and any of `midstance_speed`, `push_off`,
          `speed`, `step_time`. Or `human_speed_mps` alone.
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
            description: P₀, the push-off impulse.
            maximum: 1000000
            exclusiveMinimum: 0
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
      - oneOf:
        - type: object
          required:
          - human_speed_mps
          properties:
            half_angle:
              type: 'null'
            human_speed_mps:
              type: number
            interleg_angle:
              type: 'null'
            midstance_speed:
              type: 'null'
            push_off:
              type: 'null'
            speed:
              type: 'null'
            step_length:
              type: 'null'
            step_time:
              type: 'null'
        - type: object
          required:
          - half_angle
          - midstance_speed
          properties:
            half_angle:
              type: number
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
        - type: object
          required:
          - half_angle
          - push_off
          properties:
            half_angle:
              type: number
            human_speed_mps:
              type: 'null'
            push_off:
              type: number
        - type: object
          required:
          - half_angle
          - speed
          properties:
            half_angle:
              type: number
            human_speed_mps:
              type: 'null'
            speed:
              type: number
        - type: object
          required:
          - half_angle
          - step_time
          properties:
            half_angle:
              type: number
            human_speed_mps:
              type: 'null'
            step_time:
              type: number
        - type: object
          required:
          - interleg_angle
          - midstance_speed
          properties:
            human_speed_mps:
              type: 'null'
            interleg_angle:
              type: number
            midstance_speed:
              type: number
        - type: object
          required:
          - interleg_angle
          - push_off
          properties:
            human_speed_mps:
              type: 'null'
            interleg_angle:
              type: number
            push_off:
              type: number
        - type: object
          required:
          - interleg_angle
          - speed
          properties:
            human_speed_mps:
              type: 'null'
            interleg_angle:
              type: number
            speed:
              type: number
        - type: object
          required:
          - interleg_angle
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            interleg_angle:
              type: number
            step_time:
              type: number
        - type: object
          required:
          - step_length
          - midstance_speed
          properties:
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
            step_length:
              type: number
        - type: object
          required:
          - step_length
          - push_off
          properties:
            human_speed_mps:
              type: 'null'
            push_off:
              type: number
            step_length:
              type: number
        - type: object
          required:
          - step_length
          - speed
          properties:
            human_speed_mps:
              type: 'null'
            speed:
              type: number
            step_length:
              type: number
        - type: object
          required:
          - step_length
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            step_length:
              type: number
            step_time:
              type: number
        - type: object
          required:
          - midstance_speed
          - push_off
          properties:
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
            push_off:
              type: number
        - type: object
          required:
          - midstance_speed
          - speed
          properties:
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
            speed:
              type: number
        - type: object
          required:
          - midstance_speed
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
            step_time:
              type: number
        - type: object
          required:
          - push_off
          - speed
          properties:
            human_speed_mps:
              type: 'null'
            push_off:
              type: number
            speed:
              type: number
        - type: object
          required:
          - push_off
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            push_off:
              type: number
            step_time:
              type: number
        - type: object
          required:
          - speed
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            speed:
              type: number
            step_time:
              type: number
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
          description: The energy per step (collision loss = push-off work).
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
        si:
          oneOf:
          - $ref: '#/components/schemas/GaitSi'
            description: SI values, when `units` were given.
          - type: 'null'
        speed:
          type: number
          format: double
          description: V₀ = D₀/T₀.
        step_length:
          type: number
          format: double
          description: D₀ = 2 sin θ₀.
        step_time:
          type: number
          format: double
          description: T₀ = 2 T½(w₀, θ₀).
    GaitRequest:
      allOf:
      - type: object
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
            description: P₀, the push-off impulse.
            maximum: 1000000
            exclusiveMinimum: 0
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
      - oneOf:
        - type: object
          required:
          - human_speed_mps
          properties:
            half_angle:
              type: 'null'
            human_speed_mps:
              type: number
            interleg_angle:
              type: 'null'
            midstance_speed:
              type: 'null'
            push_off:
              type: 'null'
            speed:
              type: 'null'
            step_length:
              type: 'null'
            step_time:
              type: 'null'
        - type: object
          required:
          - half_angle
          - midstance_speed
          properties:
            half_angle:
              type: number
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
        - type: object
          required:
          - half_angle
          - push_off
          properties:
            half_angle:
              type: number
            human_speed_mps:
              type: 'null'
            push_off:
              type: number
        - type: object
          required:
          - half_angle
          - speed
          properties:
            half_angle:
              type: number
            human_speed_mps:
              type: 'null'
            speed:
              type: number
        - type: object
          required:
          - half_angle
          - step_time
          properties:
            half_angle:
              type: number
            human_speed_mps:
              type: 'null'
            step_time:
              type: number
        - type: object
          required:
          - interleg_angle
          - midstance_speed
          properties:
            human_speed_mps:
              type: 'null'
            interleg_angle:
              type: number
            midstance_speed:
              type: number
        - type: object
          required:
          - interleg_angle
          - push_off
          properties:
            human_speed_mps:
              type: 'null'
            interleg_angle:
              type: number
            push_off:
              type: number
        - type: object
          required:
          - interleg_angle
          - speed
          properties:
            human_speed_mps:
              type: 'null'
            interleg_angle:
              type: number
            speed:
              type: number
        - type: object
          required:
          - interleg_angle
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            interleg_angle:
              type: number
            step_time:
              type: number
        - type: object
          required:
          - step_length
          - midstance_speed
          properties:
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
            step_length:
              type: number
        - type: object
          required:
          - step_length
          - push_off
          properties:
            human_speed_mps:
              type: 'null'
            push_off:
              type: number
            step_length:
              type: number
        - type: object
          required:
          - step_length
          - speed
          properties:
            human_speed_mps:
              type: 'null'
            speed:
              type: number
            step_length:
              type: number
        - type: object
          required:
          - step_length
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            step_length:
              type: number
            step_time:
              type: number
        - type: object
          required:
          - midstance_speed
          - push_off
          properties:
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
            push_off:
              type: number
        - type: object
          required:
          - midstance_speed
          - speed
          properties:
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
            speed:
              type: number
        - type: object
          required:
          - midstance_speed
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            midstance_speed:
              type: number
            step_time:
              type: number
        - type: object
          required:
          - push_off
          - speed
          properties:
            human_speed_mps:
              type: 'null'
            push_off:
              type: number
            speed:
              type: number
        - type: object
          required:
          - push_off
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            push_off:
              type: number
            step_time:
              type: number
        - type: object
          required:
          - speed
          - step_time
          properties:
            human_speed_mps:
              type: 'null'
            speed:
              type: number
            step_time:
              type: number
    GaitSi:
      type: object
      description: A steady gait in SI units.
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
      - ground_force_n
      properties:
        collision_loss_j:
          type: number
          format: double
          description: C, J.
        gravity_mps2:
          type: number
          format: double
          description: g used, m/s².
        ground_force_n:
          $ref: '#/components/schemas/GroundForceSi'
          description: The margins as leg forces.
        leg_length_m:
          type: number
          format: double
          description: ℓ used, m.
        mass_kg:
          type: number
          format: double
          description: M used, kg.
        midstance_speed_mps:
          type: number
          format: double
          description: Hip speed at mid-stance, w₀√(gℓ), m/s.
        push_off_ns:
          type: number
          format: double
          description: P₀, N·s.
        push_off_work_j:
          type: number
          format: double
          description: Wₚ, J.
        speed_mps:
          type: number
          format: double
          description: V₀, m/s.
        step_length_m:
          type: number
          format: double
          description: D₀, m.
        step_time_s:
          type: number
          format: double
          description: T₀, s.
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
    GroundForceSi:
      type: object
      description: The ground-force margins as leg forces in N.
      required:
      - midstance_n
      - before_heel_strike_n
      - after_heel_strike_n
      properties:
        after_heel_strike_n:
          type: number
          format: double
          description: Just after heel-strike, N.
        before_heel_strike_n:
          type: number
          format: double
          description: Just before heel-strike, N.
        midstance_n:
          type: number
          format: double
          description: At mid-stance, N.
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
    IntervalOut:
      type: object
      description: An interval of half-angles that reach the target, with the push-off range over it.
      required:
      - min_half_angle
      - max_half_angle
      - min_push_off
      properties:
        max_half_angle:
          type: number
          format: double
          description: Largest θ, rad.
        max_push_off:
          type:
          - number
          - 'null'
          format: double
          description: Largest push-off over the interval; null when unbounded (P → ∞ as θ → 0).
        min_half_angle:
          type: number
          format: double
          description: 'Smallest θ, rad (0: the interval reaches down to arbitrarily short steps).'
        min_push_off:
          type: number
          format: double
          description: Least push-off over the interval.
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
          description: 'The least ground-force margin (per M g) every step must keep: a reserve against take-off.'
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
    MarginName:
      type: string
      description: The ground-force margin names, as in a `ground_force` object.
      enum:
      - midstance
      - before_heel_strike
      - after_heel_strike
    ObjectiveIn:
      type: string
      description: What the optimal controller minimises.
      enum:
      - nearest_nominal
      - least_work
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
          - $ref: '#/components/schemas/ReasonCode'
            description: Why not, when it is not.
          - type: 'null'
    Problem:
      type: object
      description: An RFC 9457 problem-details body.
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
            $ref: '#/components/schemas/MarginName'
          description: 'A physical failure: the margins that were too small.'
        ground_force:
          oneOf:
          - $ref: '#/components/schemas/GroundForceOut'
            description: 'A physical failure: the margins of the step tried, when one was.'
          - type: 'null'
        reason:
          oneOf:
          - $ref: '#/components/schemas/ReasonCode'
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
          - $ref: '#/components/schemas/ReasonCode'
            description: Why not, when unreachable.
          - type: 'null'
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
        to_speed:
          type: number
          format: double
          description: wᵢ₊₁, the mid-stance speed wanted at the next step.
          example: 0.5
          maximum: 1000000
          exclusiveMinimum: 0
        units:
          oneOf:
          - $ref: '#/components/schemas/UnitsIn'
            description: Units for the `si` object of the recommended step.
          - type: 'null'
      additionalProperties: false
    ReasonCode:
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
          description: 'T½(wᵢ, θ): mid-stance to heel-strike, when to push off.'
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
        second_half_time:
          type: number
          format: double
          description: 'T½(wᵢ₊₁, θ): heel-strike to the next mid-stance.'
        si:
          oneOf:
          - $ref: '#/components/schemas/StepSi'
            description: SI values, when `units` were given.
          - type: 'null'
        speed:
          type: number
          format: double
          description: V = D/T.
        step_length:
          type: number
          format: double
          description: D = 2 sin θ.
        step_time:
          type: number
          format: double
          description: T = T½(wᵢ, θ) + T½(wᵢ₊₁, θ).
        strategy_used:
          $ref: '#/components/schemas/StrategyUsed'
          description: Which controller chose the step.
        target_speed:
          type: number
          format: double
          description: w*, the speed the step was chosen to reach.
    StepSi:
      type: object
      description: A step in SI units.
      required:
      - measured_speed_mps
      - next_speed_mps
      - step_length_m
      - push_off_ns
      - step_time_s
      - first_half_time_s
      - speed_mps
      - push_off_work_j
      - collision_loss_j
      - ground_force_n
      properties:
        collision_loss_j:
          type: number
          format: double
          description: C, J.
        first_half_time_s:
          type: number
          format: double
          description: Mid-stance to heel-strike, s.
        ground_force_n:
          $ref: '#/components/schemas/GroundForceSi'
          description: The margins as leg forces.
        measured_speed_mps:
          type: number
          format: double
          description: Hip speed at the measured mid-stance, m/s.
        next_speed_mps:
          type: number
          format: double
          description: Hip speed at the next mid-stance, m/s.
        push_off_ns:
          type: number
          format: double
          description: P, N·s.
        push_off_work_j:
          type: number
          format: double
          description: Wₚ, J.
        speed_mps:
          type: number
          format: double
          description: V, m/s.
        step_length_m:
          type: number
          format: double
          description: D, m.
        step_time_s:
          type: number
          format: double
          description: T, s.
    StrategyIn:
      type: string
      description: Which controller to use.
      enum:
      - switching
      - push_off
      - step_length
      - optimal
    StrategyUsed:
      type: string
      description: The controller that chose a step.
      enum:
      - push_off
      - step_length
      - optimal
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
  responses:
    BadRequest:
      description: 'Malformed JSON (bad syntax, trailing data): the `errors` list points at where it broke.'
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
            format: int64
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
    Unprocessable:
      description: |-
        Invalid input (`errors` lists each offending value by JSON pointer), or a valid request
        with no physical answer (`reason`, with the margins of the step tried).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    UnsupportedMediaType:
      description: 'The body is not JSON (send `Content-Type: application/json`).'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
tags:
- name: gaits
  description: Steady (periodic) gaits
- name: control
  description: One-step control, reachability and capture
- name: operations
  description: Health, readiness, metrics and this document
