openapi: 3.1.0
info:
  title: flutterlab
  version: 0.1.0
  summary: Aeroservoelastic simulation, scaling and design service
  description: |
    The REST API of `flutterlab serve`: a durable job queue (SQLite) for simulations of a wing typical
    section with a trailing-edge flap (2-D Euler or Theodorsen aerodynamics, adaptive flutter
    suppression), synchronous scaling and short Theodorsen-model calculations, and the case-document
    catalogue. Every error is an RFC 9457 problem document naming the `field` to blame.

    Writes (POST) need `Authorization: Bearer <token>` when the server is bound to an address other than
    127.0.0.1, or whenever it was started with a token. The web pages are served at `/`.

    Every request must name a host the server answers to (421 otherwise: no DNS rebinding), and every
    POST must be `application/json` (415) from the same origin or from no browser page at all (403),
    so that no other web page can submit or cancel jobs. Request headers are limited to 32 KiB and 100
    lines (431), bodies to 1 MiB (413, checked against Content-Length before the body is read), and
    each request must arrive within 5 s (headers) and 10 s (body) or its connection is closed; at
    most 8 event streams are open at once (429 with Retry-After), on threads of their own.
  license:
    name: MIT
    identifier: MIT
servers:
  - url: http://127.0.0.1:8080
    description: the default `flutterlab serve`
security:
  - {}
  - bearer: []
tags:
  - name: jobs
    description: Queued simulations
  - name: calculations
    description: Synchronous calculations
  - name: catalogue
    description: Presets, airfoils, case fields, health and this document
paths:
  /:
    get:
      operationId: webPages
      summary: The web pages (scaling calculator, job console), served from the web folder
      tags: [ catalogue ]
      responses:
        '200':
          description: index.html of the web folder
          content:
            text/html:
              schema:
                type: string
        '404':
          $ref: '#/components/responses/NotFound'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/health:
    get:
      operationId: getHealth
      summary: Liveness, engine version, job counts, executor and limits
      tags: [ catalogue ]
      responses:
        '400':
          $ref: '#/components/responses/BadRequest'
        '200':
          description: The server is up
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/openapi.yaml:
    get:
      operationId: getOpenApi
      summary: This document
      tags: [ catalogue ]
      responses:
        '400':
          $ref: '#/components/responses/BadRequest'
        '200':
          description: The OpenAPI 3.1 document
          content:
            application/yaml:
              schema:
                type: string
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/presets:
    get:
      operationId: listPresets
      summary: The named cases (the paper's runs and validation cases), each as a full case document
      tags: [ catalogue ]
      responses:
        '400':
          $ref: '#/components/responses/BadRequest'
        '200':
          description: Every preset
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PresetList'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/airfoils:
    get:
      operationId: listAirfoils
      summary: The section shapes the engine knows
      tags: [ catalogue ]
      responses:
        '400':
          $ref: '#/components/responses/BadRequest'
        '200':
          description: Every airfoil family and name
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AirfoilList'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/case-fields:
    get:
      operationId: listCaseFields
      summary: Every field of the case document with its type, unit, default and range
      tags: [ catalogue ]
      responses:
        '400':
          $ref: '#/components/responses/BadRequest'
        '200':
          description: The field table
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CaseFieldList'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/summary-fields:
    get:
      operationId: listSummaryFields
      summary: Every figure a result's summary can carry, with its unit and meaning
      tags: [ catalogue ]
      responses:
        '400':
          $ref: '#/components/responses/BadRequest'
        '200':
          description: The summary-figure table (docs/summary-fields.md lists the same)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SummaryFieldList'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/jobs:
    post:
      operationId: submitJob
      summary: Queue a simulation
      description: |
        Validates the case at once (422 naming the field, 400 for malformed JSON, 415 for another content
        type, 413 past the size limit) and queues it (202 with a `Location`). A case whose result was
        computed before (same canonical case, same engine version) answers 200 at once with the stored
        result, marked `cached`. An `Idempotency-Key` makes a retried submission return the same job.
      tags: [ jobs ]
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
      requestBody:
        $ref: '#/components/requestBodies/Case'
      responses:
        '200':
          description: Already computed; the stored result is included
          headers:
            Location:
              $ref: '#/components/headers/Location'
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CachedJob'
        '202':
          description: Queued (or, with `Idempotent-Replayed`, the job of an earlier request with the same key)
          headers:
            Location:
              $ref: '#/components/headers/Location'
            Idempotent-Replayed:
              description: present (`true`) when the key named an earlier submission
              schema:
                type: string
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Job'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '409':
          $ref: '#/components/responses/Conflict'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '503':
          $ref: '#/components/responses/QueueFull'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
    get:
      operationId: listJobs
      summary: Jobs, newest first, optionally of one state; paged by `before`
      tags: [ jobs ]
      parameters:
        - name: state
          in: query
          schema:
            $ref: '#/components/schemas/JobState'
        - name: limit
          in: query
          schema:
            type: integer
            minimum: 1
            maximum: 200
            default: 50
        - name: label
          in: query
          description: only jobs submitted with this label
          schema:
            type: string
            minLength: 1
            maxLength: 200
        - name: before
          in: query
          description: only jobs with a smaller id (the `next` link sets it)
          schema:
            type: integer
            minimum: 1
      responses:
        '200':
          description: One page of jobs
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/BadRequest'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/jobs/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJob
      summary: A job with its state, progress, timestamps, error and canonical case
      tags: [ jobs ]
      responses:
        '200':
          description: The job
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobWithCase'
        '404':
          $ref: '#/components/responses/NotFound'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/jobs/{id}/full-scale:
    parameters:
      - $ref: '#/components/parameters/JobId'
    post:
      operationId: jobFullScale
      summary: A succeeded job's hinge moment, power and frequencies at full scale
      description: >-
        Takes the job's case (Ubar, mass ratio, Mach, the section's frequency ratios, the actuator and
        sampling) and result (histories, the half-decay window, or the whole run where the response did not
        halve) to a full-scale condition: the time axis in seconds, hinge moment and power histories per span
        (and for the span when `span_*` is given), their peaks with the time of each, the average and average
        positive power over the window, the full-scale frequencies of the modes and of the response or
        flutter, the peak flap rate and the actuator sizing with its tracking verdict (Eqs. 31-34).
        `{"preset": "paper"}` is the paper's condition (sea level, 10-ft chord, a = 1100 ft/s, per foot of
        span) and puts a run of the Fig. 4 case beside the paper's 0.20 and 0.164 hp/ft. A `full_scale.mach`
        other than the run's is refused (422): the loads hold at the run's Mach number only. A job whose
        result has no hinge-moment history (a flutter point, a steady flow) is 409.
      tags: [ calculations ]
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/FullScaleRequest'
            example:
              full_scale:
                chord_ft: 10
                altitude_ft: 0
                span_ft: 20
      responses:
        '200':
          description: The run at full scale
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FullScale'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '403':
          $ref: '#/components/responses/Forbidden'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/jobs/{id}/cancel:
    parameters:
      - $ref: '#/components/parameters/JobId'
    post:
      operationId: cancelJob
      summary: Cancel a job
      description: A queued job is canceled at once (200); a running one is asked to stop (202) and becomes
        `canceled` within one time step of the engine.
      tags: [ jobs ]
      responses:
        '200':
          description: Canceled
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Job'
        '202':
          description: Cancel requested; the job stops soon
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Job'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/Conflict'
        '403':
          $ref: '#/components/responses/Forbidden'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/jobs/{id}/result:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobResult
      summary: The result of a succeeded job, as JSON (whole or one part) or (Accept text/csv) the time histories as
        CSV
      tags: [ jobs ]
      parameters:
        - name: table
          in: query
          description: with Accept text/csv, a result table (e.g. a sweep's points) instead of the histories; with
            `part=table`, the table to answer as JSON
          schema:
            type: string
        - name: part
          in: query
          description: |
            One piece of the result, for a page that loads what its panels need:
            `summary`: the result without its histories, table rows and flow fields; `history_rows`,
            `history_columns` (the history columns that have numbers), `fields_tbar` (the snapshots'
            instants) and each table's `row_count` say what the other parts hold.
            `history`: `{part, history}`. `table` (with `table=NAME`): `{part, name, table}` with its rows
            and views. `fields`: `{part, fields}`, with `snapshot=K` only the K-th.
          schema:
            type: string
            enum: [ summary, history, table, fields ]
        - name: snapshot
          in: query
          description: with `part=fields`, the one snapshot to answer (0-based, in the order of `fields_tbar`)
          schema:
            type: integer
            minimum: 0
      responses:
        '200':
          description: The result, or the part asked for
          headers:
            Flutterlab-Cached:
              description: '`true` when the job took a result computed before'
              schema:
                type: string
                enum: [ 'true', 'false' ]
          content:
            application/json:
              schema:
                oneOf:
                  - $ref: '#/components/schemas/RunResult'
                  - $ref: '#/components/schemas/ResultPart'
            text/csv:
              schema:
                type: string
                description: a header line `tbar,xi,alpha_deg,beta_deg,beta_cmd_deg,cl,cm,ch,sensor,power_coefficient`, then
                  one row per time step
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '406':
          $ref: '#/components/responses/NotAcceptable'
        '409':
          $ref: '#/components/responses/Conflict'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/jobs/{id}/events:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: streamJobEvents
      summary: Server-Sent Events of a job
      description: |
        `event: progress` with a JobProgressEvent each time the progress changes, then one
        `event: state` with the whole Job once it is succeeded, failed or canceled, then the stream
        ends. Each event has an `id`. A comment line keeps an idle stream alive every 10 s.
      tags: [ jobs ]
      responses:
        '200':
          description: The event stream
          content:
            text/event-stream:
              schema:
                type: string
                description: 'blocks of `id: N`, `event: progress|state` and `data: <JSON>` lines'
                contentMediaType: application/json
                contentSchema:
                  description: the JSON of each event's data line
                  anyOf:
                    - $ref: '#/components/schemas/JobProgressEvent'
                    - $ref: '#/components/schemas/Job'
        '404':
          $ref: '#/components/responses/NotFound'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/run:
    post:
      operationId: runSynchronously
      summary: A short Theodorsen-model run or classical flutter point, answered inline
      description: |
        For `aero_model: theodorsen` with kind `response`, `flutter` or `closed_loop`, simulated time up
        to the server's `max_sync_tbar_end` and a few seconds of wall time; anything else is refused with
        422 naming the field and pointing at POST /v1/jobs. With the server's default executor the run
        is computed in a worker process of its own, so a fault of the engine ends that process, never
        the server (500).
      tags: [ calculations ]
      requestBody:
        $ref: '#/components/requestBodies/Case'
      responses:
        '200':
          description: The result
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/RunResult'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '429':
          $ref: '#/components/responses/TooManyRequests'
        '500':
          description: >-
            The run ended the worker process it ran in (a crash, an abort, the out-of-memory killer);
            `detail` names what ended it. The server goes on, and the next run starts another worker
            process.
          content:
            application/problem+json:
              schema:
                $ref: '#/components/schemas/Problem'
        '403':
          $ref: '#/components/responses/Forbidden'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/scaling:
    get:
      operationId: listScalingOperations
      summary: The scaling operations POST /v1/scaling/{operation} knows
      tags: [ calculations ]
      responses:
        '400':
          $ref: '#/components/responses/BadRequest'
        '200':
          description: The operation names
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ScalingOperations'
        '421':
          $ref: '#/components/responses/MisdirectedRequest'
        '431':
          $ref: '#/components/responses/HeadersTooLarge'
  /v1/scaling/ratios:
    post:
      operationId: scaleRatios
      summary: "Scale ratios, model / full scale: from n_L, n_M, n_T, from length, velocity and density ratios, or
        from two flight conditions; every derived ratio, and values carried across"
      tags:
        - calculations
      description: Synchronous. Every dimensional field carries its unit in its name (chord_ft) or is {"value",
        "unit"}; unknown fields, units of the wrong dimension and a quantity given twice are 422 naming the
        field. Ratios are model / full scale.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ScalingRatiosRequest"
      responses:
        "200":
          description: The answer of ratios
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ScalingRatiosAnswer"
        "400":
          $ref: "#/components/responses/BadRequest"
        "401":
          $ref: "#/components/responses/Unauthorized"
        "403":
          $ref: "#/components/responses/Forbidden"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "421":
          $ref: "#/components/responses/MisdirectedRequest"
        "422":
          $ref: "#/components/responses/InvalidInput"
        "431":
          $ref: "#/components/responses/HeadersTooLarge"
  /v1/scaling/groups:
    post:
      operationId: scaleGroups
      summary: The paper's nondimensional groups of a wing description
      tags:
        - calculations
      description: Synchronous. Every dimensional field carries its unit in its name (chord_ft) or is {"value",
        "unit"}; unknown fields, units of the wrong dimension and a quantity given twice are 422 naming the
        field. Ratios are model / full scale.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ScalingGroupsRequest"
      responses:
        "200":
          description: The answer of groups
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ScalingGroupsAnswer"
        "400":
          $ref: "#/components/responses/BadRequest"
        "401":
          $ref: "#/components/responses/Unauthorized"
        "403":
          $ref: "#/components/responses/Forbidden"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "421":
          $ref: "#/components/responses/MisdirectedRequest"
        "422":
          $ref: "#/components/responses/InvalidInput"
        "431":
          $ref: "#/components/responses/HeadersTooLarge"
  /v1/scaling/similarity:
    post:
      operationId: scaleSimilarity
      summary: Which groups a model fails to match against a full-scale wing, and what that costs
      tags:
        - calculations
      description: Synchronous. Every dimensional field carries its unit in its name (chord_ft) or is {"value",
        "unit"}; unknown fields, units of the wrong dimension and a quantity given twice are 422 naming the
        field. Ratios are model / full scale.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ScalingSimilarityRequest"
      responses:
        "200":
          description: The answer of similarity
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ScalingSimilarityAnswer"
        "400":
          $ref: "#/components/responses/BadRequest"
        "401":
          $ref: "#/components/responses/Unauthorized"
        "403":
          $ref: "#/components/responses/Forbidden"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "421":
          $ref: "#/components/responses/MisdirectedRequest"
        "422":
          $ref: "#/components/responses/InvalidInput"
        "431":
          $ref: "#/components/responses/HeadersTooLarge"
  /v1/scaling/convert:
    post:
      operationId: scaleConvert
      summary: A run's nondimensional hinge moment and power (values or histories) in model and full-scale units
      tags:
        - calculations
      description: Synchronous. Every dimensional field carries its unit in its name (chord_ft) or is {"value",
        "unit"}; unknown fields, units of the wrong dimension and a quantity given twice are 422 naming the
        field. Ratios are model / full scale.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ScalingConvertRequest"
      responses:
        "200":
          description: The answer of convert
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ScalingConvertAnswer"
        "400":
          $ref: "#/components/responses/BadRequest"
        "401":
          $ref: "#/components/responses/Unauthorized"
        "403":
          $ref: "#/components/responses/Forbidden"
        "404":
          $ref: "#/components/responses/NotFound"
        "409":
          $ref: "#/components/responses/Conflict"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "421":
          $ref: "#/components/responses/MisdirectedRequest"
        "422":
          $ref: "#/components/responses/InvalidInput"
        "431":
          $ref: "#/components/responses/HeadersTooLarge"
  /v1/scaling/actuator:
    post:
      operationId: scaleActuator
      summary: "Actuator sizing: hinge moment, rate and power a flap actuator needs at model and full scale"
      tags:
        - calculations
      description: Synchronous. Every dimensional field carries its unit in its name (chord_ft) or is {"value",
        "unit"}; unknown fields, units of the wrong dimension and a quantity given twice are 422 naming the
        field. Ratios are model / full scale.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ScalingActuatorRequest"
      responses:
        "200":
          description: The answer of actuator
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ScalingActuatorAnswer"
        "400":
          $ref: "#/components/responses/BadRequest"
        "401":
          $ref: "#/components/responses/Unauthorized"
        "403":
          $ref: "#/components/responses/Forbidden"
        "404":
          $ref: "#/components/responses/NotFound"
        "409":
          $ref: "#/components/responses/Conflict"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "421":
          $ref: "#/components/responses/MisdirectedRequest"
        "422":
          $ref: "#/components/responses/InvalidInput"
        "431":
          $ref: "#/components/responses/HeadersTooLarge"
  /v1/scaling/atmosphere:
    post:
      operationId: scaleAtmosphere
      summary: The standard atmosphere at one or more altitudes
      tags:
        - calculations
      description: Synchronous. Every dimensional field carries its unit in its name (chord_ft) or is {"value",
        "unit"}; unknown fields, units of the wrong dimension and a quantity given twice are 422 naming the
        field. Ratios are model / full scale.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ScalingAtmosphereRequest"
      responses:
        "200":
          description: The answer of atmosphere
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ScalingAtmosphereAnswer"
        "400":
          $ref: "#/components/responses/BadRequest"
        "401":
          $ref: "#/components/responses/Unauthorized"
        "403":
          $ref: "#/components/responses/Forbidden"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "421":
          $ref: "#/components/responses/MisdirectedRequest"
        "422":
          $ref: "#/components/responses/InvalidInput"
        "431":
          $ref: "#/components/responses/HeadersTooLarge"
  /v1/scaling/presets:
    post:
      operationId: scalePresets
      summary: The worked examples, each a request of one of the operations
      tags:
        - calculations
      description: Synchronous. Every dimensional field carries its unit in its name (chord_ft) or is {"value",
        "unit"}; unknown fields, units of the wrong dimension and a quantity given twice are 422 naming the
        field. Ratios are model / full scale.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: "#/components/schemas/ScalingPresetsRequest"
      responses:
        "200":
          description: The answer of presets
          content:
            application/json:
              schema:
                $ref: "#/components/schemas/ScalingPresetsAnswer"
        "400":
          $ref: "#/components/responses/BadRequest"
        "401":
          $ref: "#/components/responses/Unauthorized"
        "403":
          $ref: "#/components/responses/Forbidden"
        "415":
          $ref: "#/components/responses/UnsupportedMediaType"
        "421":
          $ref: "#/components/responses/MisdirectedRequest"
        "422":
          $ref: "#/components/responses/InvalidInput"
        "431":
          $ref: "#/components/responses/HeadersTooLarge"
components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer
      description: the token given to `flutterlab serve --token` or in FLUTTERLAB_TOKEN; required for writes off 127.0.0.1
  parameters:
    JobId:
      name: id
      in: path
      required: true
      schema:
        type: integer
        minimum: 1
    IdempotencyKey:
      name: Idempotency-Key
      in: header
      description: 1-200 visible ASCII characters; a retried submission with the same key and case returns the same
        job, with a different case 409
      schema:
        type: string
        minLength: 1
        maxLength: 200
  headers:
    Location:
      description: the job's URL, /v1/jobs/{id}
      schema:
        type: string
    RetryAfter:
      description: seconds to wait before retrying
      schema:
        type: integer
  requestBodies:
    Case:
      required: true
      description: a case document, or a preset with overrides (nested like a case document or as dotted paths,
        {"flow.mach" - 0.8})
      content:
        application/json:
          schema:
            oneOf:
              - $ref: '#/components/schemas/CaseDocument'
              - $ref: '#/components/schemas/PresetDocument'
          examples:
            preset:
              value:
                preset: naca0012_m080_a125
                overrides:
                  flow.mach: 0.78
            theodorsen_response:
              value:
                kind: response
                flow:
                  aero_model: theodorsen
                initial:
                  alpha_deg: 1.0
                timeline:
                  tbar_end: 10
  responses:
    Forbidden:
      description: >-
        A write (POST) from another origin: the request's `Origin` is neither absent nor the server's own
        (`http://` + the Host it was sent to). `field` is `Origin`.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    MisdirectedRequest:
      description: >-
        The `Host` header names a host this server does not answer to (DNS rebinding). Accepted are localhost,
        127.0.0.1, ::1, the bound address, the address connected to, and every `--public-host`. `field` is
        `Host`.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    HeadersTooLarge:
      description: >-
        More than 100 header lines, a header line over 8,192 bytes, or more than 32 KiB of request line and
        headers (`max_header_bytes` in /v1/health); the connection is closed after it
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    BadRequest:
      description: >-
        Malformed JSON (not JSON, nested deeper than 64 levels, a key twice, bytes after the document, a
        number beyond a double; `field` names where), malformed query parameters, or a request that could not
        be read (the connection is closed after it)
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Unauthorized:
      description: A write without the bearer token this server needs
      headers:
        WWW-Authenticate:
          schema:
            type: string
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    NotFound:
      description: No such route, job or operation
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    NotAcceptable:
      description: CSV asked for a result without time histories (or without the named table)
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    Conflict:
      description: >-
        The job is not in a state that allows this (no result yet, already finished), the Idempotency-Key was
        used for another case, or the stored result was found missing or altered (its SHA-256 is checked on
        every read): the job is then failed with error kind `storage`, and submitting the case again computes
        it again
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    ContentTooLarge:
      description: >-
        The body is larger than the server accepts (max_body_bytes in /v1/health). An announced Content-Length
        past it is answered before the body is read (also to `Expect: 100-continue`); a chunked body is cut
        off once it passes it. The connection is closed after the answer.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    UnsupportedMediaType:
      description: >-
        Every POST (cancel included, whose body may be empty or `{}`) takes `Content-Type: application/json`;
        `field` is `Content-Type`. A form or text/plain POST, which any web page can send, is refused.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    InvalidInput:
      description: A field is of the wrong type, out of range, unknown, or past a server limit (mesh size, simulated
        time); `field` names it
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    TooManyRequests:
      description: Too many event streams or synchronous runs at once
      headers:
        Retry-After:
          $ref: '#/components/headers/RetryAfter'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
    QueueFull:
      description: The job queue holds max_queued jobs
      headers:
        Retry-After:
          $ref: '#/components/headers/RetryAfter'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
  schemas:
    FullScaleRequest:
      type: object
      additionalProperties: false
      properties:
        full_scale:
          type: object
          description: >-
            The full-scale condition, as in /v1/scaling/convert: chord (`chord_ft`, `chord_m`, ...), altitude
            or density, speed of sound or temperature offset, optionally span; the Mach number is the run's
        preset:
          type: string
          enum: [ paper ]
        window_tbar:
          type: array
          description: the averaging window [tbar_1, tbar_2]; default the half-decay interval
          items:
            type: number
          minItems: 2
          maxItems: 2
        safety_factor:
          type: number
          description: on the actuator's demand (default 1.25)
    FullScale:
      type: object
      required:
        [
          kind,
          run,
          conditions,
          scales,
          window_tbar,
          window_source,
          peaks,
          frequencies,
          history,
          actuator,
          notes
        ]
      properties:
        kind:
          type: string
        run:
          type: object
          description: Ubar, mass ratio, Mach, airfoil and hinge of the run
        condition_source:
          type: string
        conditions:
          type: object
          description: the full-scale condition resolved (chord, density, speed, speed of sound, pitch frequency)
        scales:
          type: object
          description: hinge moment per unit Ch, power per unit power coefficient, seconds per tbar
        window_tbar:
          type: [ array, 'null' ]
          items:
            type: number
        window_source:
          type: string
        average_power:
          type: [ object, 'null' ]
        average_positive_power:
          type: [ object, 'null' ]
        power_at_tbar:
          type: object
        peaks:
          type: object
          description: each {value, tbar, t_s}, the largest magnitude of each history at full scale
        frequencies:
          type: object
          description: pitch_hz, plunge_hz, flap_hz and, where the result has them, response_hz, flutter_hz
        history:
          type: object
          description: tbar, t_s and the hinge moment and power histories at full scale
        actuator:
          type: object
          description: the actuator operation's demand, tracking verdict and full-scale sizing
        paper:
          type: object
          description: with the paper preset and a Fig. 4 run, the paper's values
        notes:
          type: array
          items:
            type: string
    Problem:
      type: object
      description: RFC 9457 problem details, with the case field to blame
      required: [ type, title, status, detail, field, errors ]
      properties:
        type:
          type: string
        title:
          type: string
        status:
          type: integer
          minimum: 400
          maximum: 599
        detail:
          type: string
        message:
          type: string
          description: the same text as detail
        field:
          type: string
          description: dotted path of the case field (or the header or parameter) to blame; empty when none
        errors:
          type: array
          items:
            type: object
            required: [ field, message ]
            properties:
              field:
                type: string
              message:
                type: string
    JobState:
      type: string
      enum: [ queued, running, succeeded, failed, canceled ]
    JobProgress:
      type: object
      required: [ fraction, stage, tbar, iteration ]
      properties:
        fraction:
          type: number
          minimum: 0
          maximum: 1
        stage:
          type: string
        tbar:
          description: current time, tbar = omega_alpha t / (2 pi), where the run has one
          type: [ number, 'null' ]
        iteration:
          description: current iteration, where the run has one
          type: [ integer, 'null' ]
    JobError:
      type: object
      required: [ kind, message, field ]
      properties:
        kind:
          type: string
          enum: [ input, divergence, storage, system, internal ]
        message:
          type: string
        field:
          type: string
    Job:
      type: object
      required:
        [
          id,
          state,
          kind,
          cached,
          progress,
          attempts,
          cancel_requested,
          error,
          created_at,
          started_at,
          finished_at,
          input_hash,
          links
        ]
      properties:
        id:
          type: integer
          minimum: 1
        state:
          $ref: '#/components/schemas/JobState'
        kind:
          type: string
        cached:
          type: boolean
          description: the result was computed before and taken from the cache
        progress:
          $ref: '#/components/schemas/JobProgress'
        attempts:
          type: integer
          minimum: 0
          description: runs started; above 1 when a crash interrupted a run
        cancel_requested:
          type: boolean
        error:
          oneOf:
            - type: 'null'
            - $ref: '#/components/schemas/JobError'
        created_at:
          type: string
          format: date-time
        started_at:
          type: [ string, 'null' ]
          format: date-time
        finished_at:
          type: [ string, 'null' ]
          format: date-time
        input_hash:
          type: string
          pattern: ^[0-9a-f]{64}$
          description: SHA-256 of the engine version and the canonical case; the cache key
        label:
          type: [ string, 'null' ]
          description: the label given at submission, if any
        links:
          type: object
          required: [ self, result, events, cancel ]
          properties:
            self:
              type: string
            result:
              type: string
            events:
              type: string
            cancel:
              type: string
    JobWithCase:
      allOf:
        - $ref: '#/components/schemas/Job'
        - type: object
          required: [ case ]
          properties:
            case:
              $ref: '#/components/schemas/CaseDocument'
    CachedJob:
      allOf:
        - $ref: '#/components/schemas/Job'
        - type: object
          required: [ result ]
          properties:
            result:
              $ref: '#/components/schemas/RunResult'
    JobList:
      type: object
      required: [ jobs, next ]
      properties:
        jobs:
          type: array
          items:
            $ref: '#/components/schemas/Job'
        next:
          type: [ string, 'null' ]
          description: the URL of the next page, or null on the last
    JobProgressEvent:
      type: object
      required: [ id, state, progress ]
      properties:
        id:
          type: integer
        state:
          $ref: '#/components/schemas/JobState'
        progress:
          $ref: '#/components/schemas/JobProgress'
    RunResult:
      type: object
      description: What a run returns (docs/design.md 5). Angles in degrees; time in tbar.
      required: [ kind, engine_version, case, summary, tables, notes ]
      properties:
        kind:
          type: string
        engine_version:
          type: string
        case:
          $ref: '#/components/schemas/CaseDocument'
        summary:
          type: object
          description: named figures (growth_rate_per_tbar, flutter_ubar, suppressed, ...); NaN is null
          additionalProperties:
            type: [ number, boolean, string, 'null' ]
        history:
          type: object
          description: time histories as columns of equal length
          required: [ tbar, xi, alpha_deg, beta_deg, beta_cmd_deg, cl, cm, ch, sensor, power_coefficient ]
          properties:
            tbar:
              $ref: '#/components/schemas/Column'
            xi:
              $ref: '#/components/schemas/Column'
            alpha_deg:
              $ref: '#/components/schemas/Column'
            beta_deg:
              $ref: '#/components/schemas/Column'
            beta_cmd_deg:
              $ref: '#/components/schemas/Column'
            cl:
              $ref: '#/components/schemas/Column'
            cm:
              $ref: '#/components/schemas/Column'
            ch:
              $ref: '#/components/schemas/Column'
            sensor:
              $ref: '#/components/schemas/Column'
            power_coefficient:
              $ref: '#/components/schemas/Column'
          additionalProperties:
            $ref: '#/components/schemas/Column'
        tables:
          type: object
          additionalProperties:
            type: object
            required: [ columns, rows ]
            properties:
              columns:
                type: array
                items:
                  type: string
              rows:
                type: array
                items:
                  type: array
                  items:
                    type: [ number, 'null' ]
              row_count:
                type: integer
                description: on `?part=summary` answers, the rows the whole result has
              views:
                type: array
                description: how the table is drawn, declared by the engine (every table a kind produces has one)
                items:
                  $ref: '#/components/schemas/TableView'
        part:
          type: string
          enum: [ summary ]
          description: present on `?part=summary` answers, whose tables have no rows (see `row_count`)
        history_rows:
          type: integer
          description: on `?part=summary` answers of results with histories, the time steps they have
        history_columns:
          type: array
          description: on `?part=summary` answers of results with histories, the history columns that hold numbers
          items:
            type: string
        fields_tbar:
          type: array
          description: on `?part=summary` answers of results with flow-field snapshots, their instants
            (`?part=fields&snapshot=K`)
          items:
            type: [ number, 'null' ]
        table_order:
          type: array
          description: the names of `tables` in the order the engine made them (the most telling first)
          items:
            type: string
        fields:
          type: array
          description: |
            Euler response and closed_loop: flow-field snapshots at output.field_snapshots_tbar (the
            first step at or after each), on the O-mesh node by node (index j * ni + i, ni around, nj
            rings out; positions in chords), values to 6 significant digits. At most 12, on meshes up
            to 16,384 nodes.
          items:
            type: object
            required: [ tbar, ni, nj, x, y, mach, cp ]
            properties:
              tbar:
                type: number
              ni:
                type: integer
              nj:
                type: integer
              x:
                $ref: '#/components/schemas/Column'
              y:
                $ref: '#/components/schemas/Column'
              mach:
                $ref: '#/components/schemas/Column'
              cp:
                $ref: '#/components/schemas/Column'
        notes:
          type: array
          items:
            type: string
    ResultPart:
      type: object
      description: |
        One piece of a result (`GET /v1/jobs/{id}/result?part=history|table|fields`), exactly as it is
        in the whole result: the histories, one table with its rows and views, or the flow-field
        snapshots (all, or the one `snapshot=K` names).
      required: [ part ]
      properties:
        part:
          type: string
          enum: [ history, table, fields ]
        history:
          type: object
          description: the time histories as columns of equal length (empty for a result without)
          additionalProperties:
            $ref: '#/components/schemas/Column'
        name:
          type: string
          description: the table's name (`part=table`)
        table:
          type: object
          required: [ columns, rows ]
          properties:
            columns:
              type: array
              items:
                type: string
            rows:
              type: array
              items:
                type: array
                items:
                  type: [ number, 'null' ]
            views:
              type: array
              items:
                $ref: '#/components/schemas/TableView'
        fields:
          type: array
          items:
            type: object
            required: [ tbar, ni, nj, x, y, mach, cp ]
            properties:
              tbar:
                type: number
              ni:
                type: integer
              nj:
                type: integer
              x:
                $ref: '#/components/schemas/Column'
              y:
                $ref: '#/components/schemas/Column'
              mach:
                $ref: '#/components/schemas/Column'
              cp:
                $ref: '#/components/schemas/Column'
    TableView:
      type: object
      description: |
        One plot of a result table: the y columns against x (`lines` or `points`), one series per
        distinct value of `series_column` when given (a mode, a surface side); `map`: cells over x and
        the first y coloured by one of `values`. Marks sit at summary figures of the same result: a
        point at (x_summary, y_summary or y_value), a vertical line at x_summary alone, a horizontal
        line at y_summary alone.
      required: [ title, style, x, y, marks ]
      properties:
        title:
          type: string
        style:
          type: string
          enum: [ lines, points, map ]
        x:
          $ref: '#/components/schemas/PlotAxis'
        y:
          type: array
          items:
            $ref: '#/components/schemas/PlotAxis'
        series_column:
          type: string
        series_label:
          type: string
        frame_column:
          type: string
          description: rows come in blocks, one per value of this column (tbar); one block is drawn at a time
        values:
          type: array
          items:
            $ref: '#/components/schemas/PlotAxis'
        marks:
          type: array
          items:
            type: object
            required: [ label ]
            properties:
              label:
                type: string
              x_summary:
                type: string
              y_summary:
                type: string
              y_value:
                type: number
              x_table:
                type: string
                description: with x_column, on a view with a frame_column, a vertical line at that table's row of the frame
              x_column:
                type: string
    PlotAxis:
      type: object
      required: [ column, label, unit ]
      properties:
        column:
          type: string
        label:
          type: string
        unit:
          type: string
          description: empty for nondimensional figures
        log:
          type: boolean
        inverted:
          type: boolean
          description: drawn negative up (pressure coefficient)
    Column:
      type: array
      description: one value per time step; NaN is null
      items:
        type: [ number, 'null' ]
    PresetDocument:
      type: object
      required: [ preset ]
      additionalProperties: false
      properties:
        preset:
          type: string
          description: a name from GET /v1/presets
        overrides:
          type: object
          description: fields on top of the preset, nested like a case document or as dotted paths
        label:
          type: string
          minLength: 1
          maxLength: 200
          description: POST /v1/jobs only, a label for the job (see Job.label)
    PresetList:
      type: object
      required: [ presets ]
      properties:
        presets:
          type: array
          items:
            type: object
            required: [ name, description, case ]
            properties:
              name:
                type: string
              description:
                type: string
              case:
                $ref: '#/components/schemas/CaseDocument'
              paper:
                type: array
                description: what the paper publishes for this case, as summary figures (booleans as 1 or 0)
                items:
                  type: object
                  required: [ summary, value, source ]
                  properties:
                    summary:
                      type: string
                      description: a name of GET /v1/summary-fields
                    value:
                      type: number
                    source:
                      type: string
    AirfoilList:
      type: object
      required: [ airfoils ]
      properties:
        airfoils:
          type: array
          items:
            type: object
            required: [ name, family, description ]
            properties:
              name:
                type: string
              family:
                type: string
                enum: [ naca_4digit, naca_64a ]
              description:
                type: string
    CaseField:
      type: object
      required: [ path, type, unit, default, description ]
      properties:
        path:
          type: string
        type:
          type: string
          enum: [ number, integer, boolean, string, choice, number_list ]
        unit:
          type: string
        default: {}
        description:
          type: string
        minimum:
          type: number
        maximum:
          type: number
        exclusive_minimum:
          type: number
        exclusive_maximum:
          type: number
        choices:
          type: array
          items:
            type: string
    CaseFieldList:
      type: object
      required: [ fields ]
      properties:
        fields:
          type: array
          items:
            $ref: '#/components/schemas/CaseField'
    SummaryFieldList:
      type: object
      required: [ fields ]
      properties:
        fields:
          type: array
          items:
            type: object
            required: [ name, unit, description ]
            properties:
              name:
                type: string
              unit:
                type: string
                description: empty for nondimensional figures
              description:
                type: string
              at_case_field:
                type: string
                description: the case field whose value is the instant the figure is taken at (timeline.power_at_tbar)
    Health:
      type: object
      required: [ status, engine_version, schema_version, jobs, executor, connections, limits, scaling ]
      properties:
        status:
          type: string
          enum: [ ok ]
        engine_version:
          type: string
        schema_version:
          type: integer
        jobs:
          type: object
          description: the number of jobs in each state
          additionalProperties:
            type: integer
        executor:
          type: object
          required: [ name, workers, busy, alive ]
          properties:
            name:
              type: string
              enum: [ processes, local, slurm ]
              description: where jobs run (`flutterlab serve --executor`); processes, the default, runs each worker as a process of its own, so a crash of a job ends that worker and never the server
            workers:
              type: integer
            busy:
              type: integer
              description: the jobs running now
            alive:
              type: integer
              description: the workers able to take a job now; with executor processes, fewer than `workers` while a lost worker process is being replaced, and 0 when none can start (the server's stderr says why)
        connections:
          type: object
          description: open HTTP connections, those waiting for or reading a request, and open event streams
          required: [ open, reading, event_streams ]
          properties:
            open:
              type: integer
            reading:
              type: integer
            event_streams:
              type: integer
        limits:
          type: object
          required:
            [
              max_body_bytes,
              max_queued,
              max_mesh_nodes,
              max_tbar_end,
              max_sync_tbar_end,
              max_event_streams,
              max_header_bytes,
              max_reading_connections
            ]
          properties:
            max_body_bytes:
              type: integer
            max_queued:
              type: integer
            max_mesh_nodes:
              type: integer
            max_tbar_end:
              type: number
            max_sync_tbar_end:
              type: number
            max_header_bytes:
              type: integer
              description: request line and headers, bytes (431 past it)
            max_node_updates:
              type: number
              description: a job's work budget, node updates (422 past it, naming the fields it grows with)
            max_time_steps:
              type: number
              description: a job's budget of time steps over all its runs
            max_result_rows:
              type: number
              description: rows of a result's history (kinds forced, response, closed_loop; about 200 bytes of JSON each)
                and of a closed loop's table samples; past it a case is refused with 422 naming output.history_stride and
                the stride that fits, or controller.sample_period_tau
            max_reading_connections:
              type: integer
              description: connections that may wait for or read a request at once; past it the oldest is closed
            max_event_streams:
              type: integer
        scaling:
          type: boolean
          description: whether this build has the /v1/scaling routes
    ScalingOperations:
      type: object
      required: [ operations ]
      properties:
        operations:
          type: array
          items:
            type: string
    CaseDocument:
      type: object
      description: "A case document (docs/design.md 5): every field optional, each taking its default. Sections are
        objects of fields; unknown fields and out-of-range values are rejected (422) naming the field.
        Generated from the field table by api_spec/tools/sync_case_schema.mjs."
      additionalProperties: false
      properties:
        kind:
          description: "What to run: steady flow, forced motion, open-loop free response, one flutter point, a flutter
            sweep over Mach, a closed-loop (controlled) run, a suppression map, or the identification of a
            reduced-order model of the Euler loads (aero_rom)."
          type: string
          enum:
            - steady
            - forced
            - response
            - flutter
            - flutter_sweep
            - closed_loop
            - suppression_map
            - aero_rom
          default: steady
          x-unit: ""
        airfoil:
          type: object
          additionalProperties: false
          properties:
            name:
              description: "Section shape: a NACA 4-digit name (NACA0012, NACA2412) or NACA64A006 / NACA64A010."
              type: string
              default: NACA0012
              x-unit: ""
        mesh:
          type: object
          additionalProperties: false
          properties:
            preset:
              description: "O-mesh size: coarse 64 x 16, paper 128 x 32 (about 4,100 nodes), fine 256 x 64."
              type: string
              enum:
                - coarse
                - paper
                - fine
              default: paper
              x-unit: ""
            ni:
              description: "Points around the airfoil; 0 takes the preset's value. Unit: points."
              type: integer
              minimum: 0
              maximum: 1024
              default: 0
              x-unit: points
            nj:
              description: "Rings from the airfoil to the far field; 0 takes the preset's value. Unit: rings."
              type: integer
              minimum: 0
              maximum: 512
              default: 0
              x-unit: rings
            farfield_chords:
              description: "Radius of the far-field boundary. Unit: chords."
              type: number
              minimum: 2
              maximum: 200
              default: 25
              x-unit: chords
            trailing_edge_fan_chords:
              description: "Arc length from the trailing edge over which the mesh lines turn from the surface normal towards
                the trailing edge's bisector, filling the fan behind a sharp trailing edge with lines; the LE
                / TE spacing then halves with each doubling of mesh.ni, so the mesh refines there. 0: the
                lines leave along the surface normal and the fan is two cells wide on every mesh, which biases
                transonic lift high (NACA 0012 M 0.80: +3 % on the paper mesh; docs/engine.md, Grid
                convergence). 0.05 is the value measured. With the fan the multigrid smooths its residuals
                more (the cells at the trailing edge are slivers); it converged steady runs up to 1,024 x 256
                and dual-time runs up to 256 x 64, the meshes tried. Unit: chords."
              type: number
              minimum: 0
              maximum: 0.5
              default: 0
              x-unit: chords
        flow:
          type: object
          additionalProperties: false
          properties:
            mach:
              description: Freestream Mach number.
              type: number
              exclusiveMinimum: 0
              maximum: 0.95
              default: 0.8
              x-unit: ""
            alpha_deg:
              description: "Mean incidence of the freestream. Unit: deg."
              type: number
              minimum: -20
              maximum: 20
              default: 0
              x-unit: deg
            aero_model:
              description: "Aerodynamics: 2-D Euler on a moving mesh, Theodorsen's incompressible theory (finite-state in
                time), or euler_rom: a reduced-order model identified from the Euler solver at the case's
                flight condition (rom.*), stored and reused."
              type: string
              enum:
                - euler
                - theodorsen
                - euler_rom
              default: euler
              x-unit: ""
        numerics:
          type: object
          additionalProperties: false
          properties:
            scheme:
              description: "Unsteady time stepping: the paper's explicit 5-stage Runge-Kutta, or dual time (BDF2 with
                pseudo-time sub-iterations)."
              type: string
              enum:
                - explicit
                - dual_time
              default: dual_time
              x-unit: ""
            cfl:
              description: "Courant number of the steady and pseudo-time Runge-Kutta stepping (local time steps, dt = cfl V
                / sum of the dual faces' spectral radii, with implicit residual smoothing). 0: automatic, 12
                with multigrid and 6 on a single grid (the single grid stalls above about 7)."
              type: number
              minimum: 0
              maximum: 20
              default: 0
              x-unit: ""
            cfl_explicit:
              description: Courant number of the explicit time-accurate Runge-Kutta stepping (one global step).
              type: number
              exclusiveMinimum: 0
              maximum: 8
              default: 5
              x-unit: ""
            max_iterations:
              description: "Steady runs: most iterations. Unit: iterations."
              type: integer
              minimum: 1
              maximum: 200000
              default: 8000
              x-unit: iterations
            residual_drop_orders:
              description: "Steady runs: stop when the density residual fell this much. Unit: orders."
              type: number
              exclusiveMinimum: 0
              maximum: 15
              default: 8
              x-unit: orders
            k2:
              description: JST second-difference (shock) dissipation coefficient.
              type: number
              minimum: 0
              maximum: 2
              default: 0.5
              x-unit: ""
            k4:
              description: JST fourth-difference (background) dissipation coefficient.
              type: number
              minimum: 0
              maximum: 0.1
              default: 0.03125
              x-unit: ""
            steps_per_tbar:
              description: "Dual time: physical time steps per tbar (kind forced: per cycle of the motion). Unit: steps."
              type: integer
              minimum: 4
              maximum: 10000
              default: 40
              x-unit: steps
            time_order:
              description: "Dual time: the order of the backward differentiation formula in physical time, flow and
                structure: 2 (BDF2, A-stable) or 3 (BDF3, A(86 deg)-stable; its first two steps BDF1 and
                BDF2). A forced motion's loads converge at third order with BDF3 (AGARD CT5 on the paper mesh:
                the first-harmonic Cl within 0.02 % of the converged answer at 20 steps per cycle, BDF2 1.15
                %), and its frequency error is 0.02 % at 40 steps per cycle (BDF2 0.8 %); but it amplifies a
                free oscillation by about as much per cycle as BDF2 damps it (0.6 % at 40 steps), so a growth
                rate or a flutter speed is no better with it (docs/engine.md, Third-order time steps)."
              type: integer
              minimum: 2
              maximum: 3
              default: 2
              x-unit: ""
            min_steps_per_cycle:
              description: "Dual time, kinds response, flutter and flutter_sweep (Euler): the fewest time steps per cycle of
                the response's frequency. A response whose first 2 tbar show fewer at numerics.steps_per_tbar
                is run again from the start at enough steps per tbar (at most 8 times numerics.steps_per_tbar;
                the result's dtau and the flutter trials' steps_per_tbar say what was used), and a response
                that ends with fewer gets a note. BDF2 puts the frequency about (omega dt)^2 / 3 low: 1 % at
                36 steps per cycle, 11 % at 9 (docs/engine.md, Time steps that resolve the response). 0: never
                run again. Unit: steps."
              type: integer
              minimum: 0
              maximum: 1000
              default: 36
              x-unit: steps
            subiterations:
              description: "Dual time: most pseudo-time iterations (multigrid cycles) per physical step; with
                numerics.subiteration_drop_orders 0, exactly this many. Unit: iterations."
              type: integer
              minimum: 1
              maximum: 500
              default: 50
              x-unit: iterations
            subiteration_drop_orders:
              description: "Dual time: each step iterates until its density residual fell this many orders from the step's
                first iteration (at most numerics.subiterations; 0: a fixed count). The result reports the
                inner convergence (inner_* summary figures). Unit: orders."
              type: number
              minimum: 0
              maximum: 12
              default: 2
              x-unit: orders
            multigrid_levels:
              description: "Grid levels of the FAS multigrid for the steady and pseudo-time iterations, the fine mesh
                included (1: single grid). Each level has every other node of the one above; levels below 16 x
                5 nodes are left out. Unit: levels."
              type: integer
              minimum: 1
              maximum: 5
              default: 4
              x-unit: levels
            multigrid_cycle:
              description: "Multigrid cycle: v (each coarse level visited once per cycle) or w (twice)."
              type: string
              enum:
                - v
                - w
              default: w
              x-unit: ""
            subiteration_multigrid_levels:
              description: "Dual time: grid levels of the pseudo-time multigrid cycles of a step that starts from the
                extrapolation (numerics.subiteration_start extrapolated), the fine mesh included, at most
                numerics.multigrid_levels (1: the fine level alone, with the multigrid's Courant number and
                smoother; 0: numerics.multigrid_levels); a step from U_n cycles on numerics.multigrid_levels.
                In dual time the physical-time term damps the smooth errors the coarse levels are for, so 2
                levels take as many cycles per step as 4 where the step resolves the motion, each cheaper
                (fig4 1.3x, CT5 at 40 steps 1.4x faster than 4 levels from U_n, as close to the tightly
                converged flow). Below M 0.6 the 2 levels leave the CT5 motion's small Cm amplitude 0.6-1.3 %
                off the converged one (0: 0.2 %): docs/engine.md, The start and the levels of the dual-time
                cycles. Unit: levels."
              type: integer
              minimum: 0
              maximum: 5
              default: 2
              x-unit: levels
            subiteration_start:
              description: "Dual time: the first iterate of each step, extrapolated (2 U_n - U_n-1, the default) or previous
                (the last level U_n). A step where the extrapolation is the worse start (its residual above
                U_n's), and a step after one that stopped at numerics.subiterations short of its drop, start
                from U_n on every level. The drop of numerics.subiteration_drop_orders is measured from the
                residual of U_n either way (docs/engine.md, The start and the levels of the dual-time
                cycles)."
              type: string
              enum:
                - previous
                - extrapolated
              default: extrapolated
              x-unit: ""
            threads:
              description: "Threads of one Euler run: the residual, smoothing and updates split over grid rows, and whole
                runs side by side (the reduced-order identification's pulse runs, the two trials of each round
                of a full-Euler flutter search, the points of a sweep or map). 0: automatic: the cores the
                server's workers leave the job (every core for flutterlab run), the grid loops split only
                while a probe once a second finds a loop's hand-out under 0.6 us (the cores sharing a cache: 2
                threads measured 1.33-1.46x of one; with separate caches 0.65x, so then serial:
                docs/engine.md, Threads); 1: serial; 2 or more: that many, always split, at most the machine's
                cores. The result is the same to the bit for any count, so it is not part of the result cache
                key. Unit: threads."
              type: integer
              minimum: 0
              maximum: 32
              default: 0
              x-unit: threads
        structure:
          type: object
          additionalProperties: false
          properties:
            a_h:
              description: "Elastic axis from midchord, semichords, positive aft; it may lie off the chord (Isogai's case A:
                -2, half a chord ahead of the leading edge). Unit: b."
              type: number
              minimum: -3
              maximum: 3
              default: -0.2
              x-unit: b
            x_alpha:
              description: "Static unbalance S_alpha / (m b), positive when the centre of mass is aft. Unit: b."
              type: number
              minimum: -2
              maximum: 2
              default: 0.2
              x-unit: b
            r_alpha:
              description: "Radius of gyration about the elastic axis, semichords. Unit: b."
              type: number
              exclusiveMinimum: 0
              maximum: 3
              default: 0.5385
              x-unit: b
            omega_h_over_omega_alpha:
              description: Uncoupled plunge to pitch frequency ratio.
              type: number
              exclusiveMinimum: 0
              maximum: 10
              default: 0.3434
              x-unit: ""
            mu:
              description: Mass ratio m / (pi rho b^2).
              type: number
              exclusiveMinimum: 0
              maximum: 10000
              default: 60
              x-unit: ""
            x_beta:
              description: "Flap static moment about the hinge S_beta / (m b). Unit: b."
              type: number
              minimum: -1
              maximum: 1
              default: 0.008
              x-unit: b
            r_beta:
              description: "Flap radius of gyration about the hinge, semichords. Unit: b."
              type: number
              exclusiveMinimum: 0
              maximum: 1
              default: 0.06
              x-unit: b
            omega_beta_over_omega_alpha:
              description: Uncoupled flap to pitch frequency ratio.
              type: number
              exclusiveMinimum: 0
              maximum: 100
              default: 1.5
              x-unit: ""
            c_beta:
              description: "Flap hinge from midchord, semichords (0.5 = 75 % chord). Unit: b."
              type: number
              exclusiveMinimum: -1
              maximum: 0.98
              default: 0.5
              x-unit: b
            flap:
              description: "Kinds response, flutter, flutter_sweep: the flap free (spring-restrained, 3 DOF) or locked at
                initial.beta_deg (2 DOF: plunge and pitch, e.g. Isogai's section; its hinge moment is still
                reported). Closed-loop runs drive it by the actuator."
              type: string
              enum:
                - free
                - locked
              default: free
              x-unit: ""
            hinge_correction:
              description: Hinge-moment correction factor delta_n applied to Ch.
              type: number
              minimum: 0
              maximum: 1
              default: 1
              x-unit: ""
            damping_ratio:
              description: Viscous damping ratio of each uncoupled structural mode.
              type: number
              minimum: 0
              maximum: 1
              default: 0
              x-unit: ""
        speed:
          type: object
          additionalProperties: false
          properties:
            ubar:
              description: Reduced speed V / (b omega_alpha). Kinds flutter and flutter_sweep with aero_model euler start
                their search from trials at 0.6 and 1 times it, so give a speed a little above the expected
                flutter speed (docs/engine.md, The flutter search).
              type: number
              exclusiveMinimum: 0
              maximum: 100
              default: 3
              x-unit: ""
        motion:
          type: object
          additionalProperties: false
          properties:
            pitch_mean_deg:
              description: "Forced motion: mean pitch angle. Unit: deg."
              type: number
              minimum: -20
              maximum: 20
              default: 0
              x-unit: deg
            pitch_amplitude_deg:
              description: "Forced motion: pitch amplitude. Unit: deg."
              type: number
              minimum: 0
              maximum: 20
              default: 0
              x-unit: deg
            pitch_axis_x_over_c:
              description: "Forced motion: pitch axis, fraction of chord from the leading edge. Unit: c."
              type: number
              minimum: -1
              maximum: 2
              default: 0.25
              x-unit: c
            plunge_amplitude:
              description: "Forced motion: plunge amplitude in semichords. Unit: h/b."
              type: number
              minimum: 0
              maximum: 2
              default: 0
              x-unit: h/b
            flap_mean_deg:
              description: "Forced motion: mean flap angle. Unit: deg."
              type: number
              minimum: -30
              maximum: 30
              default: 0
              x-unit: deg
            flap_amplitude_deg:
              description: "Forced motion: flap amplitude. Unit: deg."
              type: number
              minimum: 0
              maximum: 30
              default: 0
              x-unit: deg
            reduced_frequency:
              description: "Forced motion: reduced frequency k = omega b / V."
              type: number
              exclusiveMinimum: 0
              maximum: 5
              default: 0.1
              x-unit: ""
            cycles:
              description: "Forced motion: number of cycles to run. Unit: cycles."
              type: number
              exclusiveMinimum: 0
              maximum: 100
              default: 3
              x-unit: cycles
        initial:
          type: object
          additionalProperties: false
          properties:
            xi:
              description: "Initial plunge, semichords (positive down). Unit: h/b."
              type: number
              minimum: -1
              maximum: 1
              default: 0
              x-unit: h/b
            alpha_deg:
              description: "Initial pitch (positive nose up). The disturbance of kind response and of an Euler flutter
                search's trials: from rest (every initial field 0) a response has no motion to fit, so such a
                search's trials start from 1 deg (with a note). Unit: deg."
              type: number
              minimum: -20
              maximum: 20
              default: 0
              x-unit: deg
            beta_deg:
              description: "Initial flap angle (positive trailing edge down). Unit: deg."
              type: number
              minimum: -30
              maximum: 30
              default: 0
              x-unit: deg
            xi_rate:
              description: "Initial plunge velocity d(h/b)/d(tau). Unit: 1/tau."
              type: number
              minimum: -1
              maximum: 1
              default: 0
              x-unit: 1/tau
            alpha_rate_deg:
              description: "Initial pitch rate d(alpha)/d(tau). Unit: deg/tau."
              type: number
              minimum: -50
              maximum: 50
              default: 0
              x-unit: deg/tau
            beta_rate_deg:
              description: "Initial flap rate d(beta)/d(tau). Unit: deg/tau."
              type: number
              minimum: -50
              maximum: 50
              default: 0
              x-unit: deg/tau
        actuator:
          type: object
          additionalProperties: false
          properties:
            beta_max_deg:
              description: "Flap position limit (paper: 4 deg in Figs. 3 and 5, 2 deg in Figs. 4, 6-8). Unit: deg."
              type: number
              exclusiveMinimum: 0
              maximum: 30
              default: 2
              x-unit: deg
            rate_deg_per_tbar:
              description: "Flap rate limit. The paper's 1 deg per (c sqrt(gamma) / a_inf) is pi Ubar / (M sqrt(gamma))
                deg/tbar: 9.37 at M 0.85, Ubar 3 (93 deg/s for a 10-ft chord). Unit: deg/tbar."
              type: number
              exclusiveMinimum: 0
              maximum: 10000
              default: 9.37
              x-unit: deg/tbar
            time_constant_tau:
              description: "First-order actuator lag; 0 is a pure rate-limited slew (the paper's numbers). Unit: tau."
              type: number
              minimum: 0
              maximum: 100
              default: 0
              x-unit: tau
            drive:
              description: "angle: the actuator output is the flap angle (an ideal position servo; delta_n then scales only
                the hinge moment and power); spring: it anchors the flap's hinge spring (K_beta (beta -
                beta_a)), so the flap is a DOF that the aerodynamic hinge moment also moves."
              type: string
              enum:
                - angle
                - spring
              default: angle
              x-unit: ""
        sensor:
          type: object
          additionalProperties: false
          properties:
            x_over_c:
              description: "Accelerometer station, fraction of chord from the leading edge (paper: 0.5 for 64A006, 0.6 for
                0012). Unit: c."
              type: number
              minimum: 0
              maximum: 1
              default: 0.5
              x-unit: c
            output_scale:
              description: "Controller output y = output_scale * gamma * vertical acceleration in a_inf^2 / c (paper: 100)."
              type: number
              exclusiveMinimum: 0
              maximum: 1000000
              default: 100
              x-unit: ""
            filter_order:
              description: "Order of the sine-Butterworth low-pass on the sensor (paper: 10); 0 = unfiltered."
              type: integer
              minimum: 0
              maximum: 20
              default: 10
              x-unit: ""
            filter_cutoff_over_nyquist:
              description: Filter cutoff as a fraction of the controller's Nyquist frequency pi / Te (not in the paper; 1 =
                anti-aliasing for the sampler).
              type: number
              exclusiveMinimum: 0
              maximum: 4
              default: 1
              x-unit: ""
            filter_steps_per_sample:
              description: "The digital filter runs this many times per sampling period Te (not in the paper). Unit: steps."
              type: integer
              minimum: 2
              maximum: 1000
              default: 8
              x-unit: steps
        controller:
          type: object
          additionalProperties: false
          properties:
            sample_period_tau:
              description: "Sampling time Te omega_alpha (paper: 0.4 pi, and 0.8 pi in Fig. 5). Unit: tau."
              type: number
              exclusiveMinimum: 0
              maximum: 100
              default: 1.2566370614359172
              x-unit: tau
            learning_samples:
              description: "Learning period with random flap motion (paper: 24). Unit: samples."
              type: integer
              minimum: 1
              maximum: 10000
              default: 24
              x-unit: samples
            learning_amplitude_deg:
              description: "Largest random flap command during learning (paper: 0.8 deg). Unit: deg."
              type: number
              minimum: 0
              maximum: 30
              default: 0.8
              x-unit: deg
            arma_order_m:
              description: "ARMA order M: 2M autoregressive and 2M moving-average coefficients (not in the paper)."
              type: integer
              minimum: 1
              maximum: 12
              default: 4
              x-unit: ""
            forgetting_factor:
              description: Forgetting factor lambda of the U-D least squares, Eq. (21) (not in the paper).
              type: number
              exclusiveMinimum: 0
              maximum: 1
              default: 0.98
              x-unit: ""
            initial_covariance:
              description: Initial covariance V_0 = this times I of the estimator (not in the paper).
              type: number
              exclusiveMinimum: 0
              maximum: 1000000000000000
              default: 1000000
              x-unit: ""
            covariance_limit:
              description: Upper bound on the estimator's U-D factors d_j, against covariance wind-up; 0 = none.
              type: number
              minimum: 0
              maximum: 1000000000000000000
              default: 100000000
              x-unit: ""
            r_w:
              description: "Weight of the flap angle in the LQ index, Eq. (22) (paper: 0.01 with Q = I). Unit: 1/rad^2."
              type: number
              exclusiveMinimum: 0
              maximum: 1000000
              default: 0.01
              x-unit: 1/rad^2
            delay_samples:
              description: "Computational delay: a command acts this many samples after its measurement. Unit: samples."
              type: integer
              minimum: 0
              maximum: 10
              default: 1
              x-unit: samples
            seed:
              description: Seed of the learning period's random flap command (a run is reproducible).
              type: integer
              minimum: 0
              maximum: 4294967295
              default: 1
              x-unit: ""
            estimator_input:
              description: "The control input beta_k of the ARMA model (Eq. 15) that the estimator and the LQ state see:
                command, the command as computed (clipped to beta_max); flap_angle, once a command has been
                held for a sample, the flap angle it reached (the two differ where the rate limit kept the
                flap from the command)."
              type: string
              enum:
                - command
                - flap_angle
              default: command
              x-unit: ""
        timeline:
          type: object
          additionalProperties: false
          properties:
            tbar_end:
              description: "End of the simulated time, in pitch periods. Unit: tbar."
              type: number
              exclusiveMinimum: 0
              maximum: 2000
              default: 30
              x-unit: tbar
            perturbation_after_samples:
              description: "Engaged samples before the perturbation (paper: typically 48). Unit: samples."
              type: integer
              minimum: 0
              maximum: 100000
              default: 48
              x-unit: samples
            perturbation_xi_rate:
              description: "Step in plunge velocity d(xi)/d(tau) = dh/dt / (b omega_alpha) (paper: -0.01). Unit: 1/tau."
              type: number
              minimum: -1
              maximum: 1
              default: -0.01
              x-unit: 1/tau
            stop_alpha_deg:
              description: "Kinds response and closed_loop: stop once |alpha| exceeds this (the flutter has shown itself; a
                response's damping is fitted to the history so far, a closed loop is not suppressed); 0 = run
                to timeline.tbar_end, except that the trial responses of an Euler flutter search use 10 x
                |initial.alpha_deg| (at least 5 deg), closed loops (either aero_model) and other Euler
                responses 15 deg. A step that fails (the flow solution, the controller's estimate, or a state
                that is no longer finite) after |alpha| has passed half of it also ends the run there (summary
                stopped_by_divergence, a note with the failure); below that the failure is the run's error.
                Unit: deg."
              type: number
              minimum: 0
              maximum: 90
              default: 0
              x-unit: deg
            power_at_tbar:
              description: "Also report the power coefficient at this instant (paper: 21). Unit: tbar."
              type: number
              minimum: 0
              maximum: 2000
              default: 21
              x-unit: tbar
        map:
          type: object
          additionalProperties: false
          properties:
            beta_max_deg:
              description: "suppression_map: flap position limits of the grid. Unit: deg."
              type: array
              items:
                type: number
                exclusiveMinimum: 0
                maximum: 30
              default:
                - 1
                - 2
                - 3
                - 4
              x-unit: deg
            sample_period_tau:
              description: "suppression_map: sampling periods Te omega_alpha of the grid. Unit: tau."
              type: array
              items:
                type: number
                exclusiveMinimum: 0
                maximum: 100
              default:
                - 1.2566370614359172
                - 2.5132741228718345
              x-unit: tau
            rate_deg_per_tbar:
              description: "suppression_map: flap rate limits of the grid (empty = actuator's). Unit: deg/tbar."
              type: array
              items:
                type: number
                exclusiveMinimum: 0
                maximum: 10000
              default: []
              x-unit: deg/tbar
            aero_model:
              description: "suppression_map: aerodynamics of every run of the grid (replaces flow.aero_model); theodorsen by
                default, since an Euler point costs about a minute."
              type: string
              enum:
                - euler
                - theodorsen
                - euler_rom
              default: theodorsen
              x-unit: ""
            seeds:
              description: "suppression_map: learning seeds per grid point (controller.seed, controller.seed + 1, ...); a
                point counts as suppressed when at least half of its runs suppress. Unit: runs."
              type: integer
              minimum: 1
              maximum: 50
              default: 1
              x-unit: runs
            verify_points:
              description: "suppression_map with aero_model euler_rom: run this many of the grid's points (the best, then
                the worst) again with full Euler and report the agreement (0: none). Unit: points."
              type: integer
              minimum: 0
              maximum: 2
              default: 0
              x-unit: points
        rom:
          type: object
          additionalProperties: false
          properties:
            amplitude_deg:
              description: "Identification: the one-step pulse of pitch and of flap (the plunge pulse is the same number in
                radians as h / b), well inside the linear range. Unit: deg."
              type: number
              exclusiveMinimum: 0
              maximum: 2
              default: 0.05
              x-unit: deg
            steps_per_chord:
              description: "Identification: dual-time steps per chord of travel (dt = 1 / (M steps_per_chord) c / a_inf); 10
                gives 39 steps per period at k 0.8 (a period is pi / k chords of travel). Unit: steps."
              type: integer
              minimum: 4
              maximum: 40
              default: 10
              x-unit: steps
            chords:
              description: "Identification: length of each pulse response in chords of travel (the loads must have settled).
                Unit: chords."
              type: number
              minimum: 5
              maximum: 200
              default: 40
              x-unit: chords
            inner_drop_orders:
              description: "Identification: each step's pseudo-time iterations until the residual fell this much. Unit:
                orders."
              type: number
              minimum: 1
              maximum: 8
              default: 4
              x-unit: orders
            inner_max:
              description: "Identification: the cap of each step's pseudo-time iterations. Unit: iterations."
              type: integer
              minimum: 1
              maximum: 500
              default: 80
              x-unit: iterations
            tail_drop_orders:
              description: "Identification: a step also stops once its residual is this many orders below the largest first
                residual of its run (the pulse's step), so the small changes of the decaying tail cost few
                iterations; 0: every step to rom.inner_drop_orders of its own. Unit: orders."
              type: number
              minimum: 0
              maximum: 12
              default: 8
              x-unit: orders
            max_order:
              description: "The model's most states (ERA order; lowered while the model is unstable). Unit: states."
              type: integer
              minimum: 1
              maximum: 200
              default: 60
              x-unit: states
            singular_value_tolerance:
              description: ERA keeps the Hankel singular values above this times the largest.
              type: number
              exclusiveMinimum: 0
              maximum: 0.1
              default: 1e-7
              x-unit: ""
            validation_amplitude_deg:
              description: "Identification: amplitude of the combined plunge, pitch and flap excitation the model is checked
                against with the full solver (the plunge in h / b is this in radians): the range it is checked
                for. Unit: deg."
              type: number
              exclusiveMinimum: 0
              maximum: 10
              default: 0.5
              x-unit: deg
            range_factor:
              description: "A run with euler_rom whose pitch or flap exceeds this many times rom.validation_amplitude_deg
                gets a note: the model is linear about the mean flow and checked only that far."
              type: number
              exclusiveMinimum: 1
              maximum: 1000
              default: 2
              x-unit: ""
        sweep:
          type: object
          additionalProperties: false
          properties:
            mach:
              description: "flutter_sweep: the Mach numbers of the sweep."
              type: array
              items:
                type: number
                exclusiveMinimum: 0
                maximum: 0.95
              default: []
              x-unit: ""
        output:
          type: object
          additionalProperties: false
          properties:
            history_stride:
              description: "Keep every n-th time step in the result's history (the first and the last always) and the table
                shocks at the same instants. Runs record and analyse every step: no summary figure depends on
                it. A server refuses a result of more rows than its limit (GET /v1/health:
                limits.max_result_rows, 250,000 by default), saying the stride that fits. Unit: steps."
              type: integer
              minimum: 1
              maximum: 100000
              default: 1
              x-unit: steps
            surface_every_tbar:
              description: "Euler response and closed_loop: keep the surface Cp(x/c) every this many tbar, at the first time
                step at or after each instant (0: none); widened to timeline.tbar_end / 400 where that is
                longer (at most 400 instants). Unit: tbar."
              type: number
              minimum: 0
              maximum: 1000
              default: 0.5
              x-unit: tbar
            field_snapshots_tbar:
              description: "Euler response and closed_loop: flow-field snapshots (Mach, Cp, ...) at these instants, at most
                12, for meshes up to 16,384 nodes (the result's size limit). Unit: tbar."
              type: array
              items:
                type: number
                minimum: 0
                maximum: 2000
              default: []
              x-unit: tbar
        label:
          type: string
          minLength: 1
          maxLength: 200
          description: "POST /v1/jobs only: a label for the job, shown in job lists and matched by GET /v1/jobs?label=;
            not part of the case, nor of its cache key"
    ScalingQuantity:
      type: object
      description: 'A dimensional value with its unit: {"value": 10, "unit": "ft"} (or write the unit in the field
        name, chord_ft)'
      required:
        - value
        - unit
      properties:
        value:
          type: number
        unit:
          type: string
      additionalProperties: false
    ScalingCondition:
      type: object
      description: "A flight condition (model or full scale): chord and speed or Mach number, air density or
        altitude; each dimensional field carries its unit in its name (chord_ft, speed_kt) or is a
        ScalingQuantity"
      properties:
        mach:
          type: number
          exclusiveMinimum: 0
        temperature_offset_k:
          type: number
        ubar:
          type: number
          exclusiveMinimum: 0
        chord:
          $ref: "#/components/schemas/ScalingQuantity"
        semichord:
          $ref: "#/components/schemas/ScalingQuantity"
        span:
          $ref: "#/components/schemas/ScalingQuantity"
        speed:
          $ref: "#/components/schemas/ScalingQuantity"
        density:
          $ref: "#/components/schemas/ScalingQuantity"
        altitude:
          $ref: "#/components/schemas/ScalingQuantity"
        speed_of_sound:
          $ref: "#/components/schemas/ScalingQuantity"
        viscosity:
          $ref: "#/components/schemas/ScalingQuantity"
        pitch_frequency:
          $ref: "#/components/schemas/ScalingQuantity"
      patternProperties:
        ^chord_(m|mm|cm|km|in|ft)$:
          type: number
          exclusiveMinimum: 0
        ^semichord_(m|mm|cm|km|in|ft)$:
          type: number
          exclusiveMinimum: 0
        ^span_(m|mm|cm|km|in|ft)$:
          type: number
          exclusiveMinimum: 0
        ^speed_(m_s|km_h|ft_s|kt|mph)$:
          type: number
          exclusiveMinimum: 0
        ^density_(kg_m3|slug_ft3|lb_ft3)$:
          type: number
          exclusiveMinimum: 0
        ^altitude_(m|mm|cm|km|in|ft)$:
          type: number
        ^speed_of_sound_(m_s|km_h|ft_s|kt|mph)$:
          type: number
          exclusiveMinimum: 0
        ^viscosity_(pa_s|slug_per_ft_s|lbf_s_per_ft2)$:
          type: number
          exclusiveMinimum: 0
        ^pitch_frequency_(hz|rad_s|deg_s|rpm)$:
          type: number
          exclusiveMinimum: 0
      additionalProperties: false
    ScalingWing:
      type: object
      description: "A wing description: the flight condition and the section (mass ratio, a_h, x_alpha, r_alpha,
        frequencies, ...)"
      properties:
        mach:
          type: number
          exclusiveMinimum: 0
        temperature_offset_k:
          type: number
        ubar:
          type: number
          exclusiveMinimum: 0
        reynolds:
          type: number
          exclusiveMinimum: 0
        gamma:
          type: number
          exclusiveMinimum: 0
        mass_ratio:
          type: number
          exclusiveMinimum: 0
        x_alpha:
          type: number
        x_beta:
          type: number
        r_alpha:
          type: number
          exclusiveMinimum: 0
        r_beta:
          type: number
          exclusiveMinimum: 0
        a_h:
          type: number
        c_beta:
          type: number
        omega_h_over_omega_alpha:
          type: number
          exclusiveMinimum: 0
        omega_beta_over_omega_alpha:
          type: number
          exclusiveMinimum: 0
        reduced_frequency:
          type: number
          exclusiveMinimum: 0
        xi0:
          type: number
        chord:
          $ref: "#/components/schemas/ScalingQuantity"
        semichord:
          $ref: "#/components/schemas/ScalingQuantity"
        span:
          $ref: "#/components/schemas/ScalingQuantity"
        speed:
          $ref: "#/components/schemas/ScalingQuantity"
        density:
          $ref: "#/components/schemas/ScalingQuantity"
        altitude:
          $ref: "#/components/schemas/ScalingQuantity"
        speed_of_sound:
          $ref: "#/components/schemas/ScalingQuantity"
        viscosity:
          $ref: "#/components/schemas/ScalingQuantity"
        pitch_frequency:
          $ref: "#/components/schemas/ScalingQuantity"
        mass_per_span:
          $ref: "#/components/schemas/ScalingQuantity"
        static_moment_per_span:
          $ref: "#/components/schemas/ScalingQuantity"
        flap_static_moment_per_span:
          $ref: "#/components/schemas/ScalingQuantity"
        pitch_inertia_per_span:
          $ref: "#/components/schemas/ScalingQuantity"
        flap_inertia_per_span:
          $ref: "#/components/schemas/ScalingQuantity"
        plunge_frequency:
          $ref: "#/components/schemas/ScalingQuantity"
        plunge_stiffness_per_span:
          $ref: "#/components/schemas/ScalingQuantity"
        pitch_stiffness_per_span:
          $ref: "#/components/schemas/ScalingQuantity"
        flap_frequency:
          $ref: "#/components/schemas/ScalingQuantity"
        flap_stiffness_per_span:
          $ref: "#/components/schemas/ScalingQuantity"
        oscillation_frequency:
          $ref: "#/components/schemas/ScalingQuantity"
        plunge_amplitude:
          $ref: "#/components/schemas/ScalingQuantity"
        pitch_amplitude:
          $ref: "#/components/schemas/ScalingQuantity"
        flap_amplitude:
          $ref: "#/components/schemas/ScalingQuantity"
        pitch_phase:
          $ref: "#/components/schemas/ScalingQuantity"
        flap_phase:
          $ref: "#/components/schemas/ScalingQuantity"
      patternProperties:
        ^chord_(m|mm|cm|km|in|ft)$:
          type: number
          exclusiveMinimum: 0
        ^semichord_(m|mm|cm|km|in|ft)$:
          type: number
          exclusiveMinimum: 0
        ^span_(m|mm|cm|km|in|ft)$:
          type: number
          exclusiveMinimum: 0
        ^speed_(m_s|km_h|ft_s|kt|mph)$:
          type: number
          exclusiveMinimum: 0
        ^density_(kg_m3|slug_ft3|lb_ft3)$:
          type: number
          exclusiveMinimum: 0
        ^altitude_(m|mm|cm|km|in|ft)$:
          type: number
        ^speed_of_sound_(m_s|km_h|ft_s|kt|mph)$:
          type: number
          exclusiveMinimum: 0
        ^viscosity_(pa_s|slug_per_ft_s|lbf_s_per_ft2)$:
          type: number
          exclusiveMinimum: 0
        ^pitch_frequency_(hz|rad_s|deg_s|rpm)$:
          type: number
          exclusiveMinimum: 0
        ^mass_per_span_(kg_per_m|slug_per_ft|lb_per_ft|lb_per_in)$:
          type: number
          exclusiveMinimum: 0
        ^static_moment_per_span_(kg|g|lb|slug|kg_m_per_m|slug_ft_per_ft)$:
          type: number
        ^flap_static_moment_per_span_(kg|g|lb|slug|kg_m_per_m|slug_ft_per_ft)$:
          type: number
        ^pitch_inertia_per_span_(kg_m2_per_m|slug_ft2_per_ft)$:
          type: number
          exclusiveMinimum: 0
        ^flap_inertia_per_span_(kg_m2_per_m|slug_ft2_per_ft)$:
          type: number
          exclusiveMinimum: 0
        ^plunge_frequency_(hz|rad_s|deg_s|rpm)$:
          type: number
          exclusiveMinimum: 0
        ^plunge_stiffness_per_span_(pa|kpa|n_per_m2|psf|lbf_per_ft2|psi)$:
          type: number
          exclusiveMinimum: 0
        ^pitch_stiffness_per_span_(n|kn|lbf|n_m_per_m|lbf_ft_per_ft|lbf_in_per_in)$:
          type: number
          exclusiveMinimum: 0
        ^flap_frequency_(hz|rad_s|deg_s|rpm)$:
          type: number
          exclusiveMinimum: 0
        ^flap_stiffness_per_span_(n|kn|lbf|n_m_per_m|lbf_ft_per_ft|lbf_in_per_in)$:
          type: number
          exclusiveMinimum: 0
        ^oscillation_frequency_(hz|rad_s|deg_s|rpm)$:
          type: number
          exclusiveMinimum: 0
        ^plunge_amplitude_(m|mm|cm|km|in|ft)$:
          type: number
        ^pitch_amplitude_(rad|deg)$:
          type: number
        ^flap_amplitude_(rad|deg)$:
          type: number
        ^pitch_phase_(rad|deg)$:
          type: number
        ^flap_phase_(rad|deg)$:
          type: number
      additionalProperties: false
    ScalingValues:
      type: object
      description: Named dimensional values to carry across scale, each with its unit in its name
        (pitch_frequency_hz, weight_lb)
      additionalProperties:
        type: number
    ScalingHistory:
      type: object
      description: Nondimensional histories of a run (as in a result's history); tbar and at least one of the
        others, of equal length
      required:
        - tbar
      properties:
        tbar:
          type: array
          items:
            type: number
          maxItems: 20000
        ch:
          type: array
          items:
            type: number
          maxItems: 20000
        beta_deg:
          type: array
          items:
            type: number
          maxItems: 20000
        power_coefficient:
          type: array
          items:
            type: number
          maxItems: 20000
        xi:
          type: array
          items:
            type: number
          maxItems: 20000
        alpha_deg:
          type: array
          items:
            type: number
          maxItems: 20000
        beta_cmd_deg:
          type: array
          items:
            type: number
          maxItems: 20000
        cl:
          type: array
          items:
            type: number
          maxItems: 20000
        cm:
          type: array
          items:
            type: number
          maxItems: 20000
        sensor:
          type: array
          items:
            type: number
          maxItems: 20000
      additionalProperties: false
    ScalingRatiosRequest:
      type: object
      description: n_L, n_M, n_T, or length, velocity and density ratios (model / full scale), or a model and a
        full-scale condition; optional values to carry across
      properties:
        preset:
          type: string
          description: a named request (operation presets lists them); the other fields are applied over it
        n_L:
          type: number
          exclusiveMinimum: 0
        n_M:
          type: number
          exclusiveMinimum: 0
        n_T:
          type: number
          exclusiveMinimum: 0
        length_ratio:
          type: number
          exclusiveMinimum: 0
        velocity_ratio:
          type: number
          exclusiveMinimum: 0
        density_ratio:
          type: number
          exclusiveMinimum: 0
        model:
          $ref: "#/components/schemas/ScalingCondition"
        full_scale:
          $ref: "#/components/schemas/ScalingCondition"
        model_values:
          $ref: "#/components/schemas/ScalingValues"
        full_scale_values:
          $ref: "#/components/schemas/ScalingValues"
      additionalProperties: false
    ScalingGroupsRequest:
      type: object
      required:
        - wing
      properties:
        preset:
          type: string
          description: a named request (operation presets lists them); the other fields are applied over it
        wing:
          $ref: "#/components/schemas/ScalingWing"
      additionalProperties: false
    ScalingSimilarityRequest:
      type: object
      required:
        - model
        - full_scale
      properties:
        preset:
          type: string
          description: a named request (operation presets lists them); the other fields are applied over it
        relative_tolerance:
          type: number
          exclusiveMinimum: 0
        location_tolerance:
          type: number
          exclusiveMinimum: 0
        angle_tolerance_deg:
          type: number
          exclusiveMinimum: 0
        model:
          $ref: "#/components/schemas/ScalingWing"
        full_scale:
          $ref: "#/components/schemas/ScalingWing"
      additionalProperties: false
    ScalingConvertRequest:
      type: object
      properties:
        preset:
          type: string
          description: a named request (operation presets lists them); the other fields are applied over it
        job:
          type: integer
          minimum: 1
          description: a succeeded job whose run (Ubar, mu, Mach, histories, averaging window) fills what the request
            leaves out
        n_L:
          type: number
          exclusiveMinimum: 0
        n_M:
          type: number
          exclusiveMinimum: 0
        n_T:
          type: number
          exclusiveMinimum: 0
        length_ratio:
          type: number
          exclusiveMinimum: 0
        velocity_ratio:
          type: number
          exclusiveMinimum: 0
        density_ratio:
          type: number
          exclusiveMinimum: 0
        ubar:
          type: number
          exclusiveMinimum: 0
        mass_ratio:
          type: number
          exclusiveMinimum: 0
        ch:
          type: number
        power_coefficient:
          type: number
        average_power_coefficient:
          type: number
        tbar_1:
          type: number
        tbar_2:
          type: number
        model:
          $ref: "#/components/schemas/ScalingCondition"
        full_scale:
          $ref: "#/components/schemas/ScalingCondition"
        history:
          $ref: "#/components/schemas/ScalingHistory"
      additionalProperties: false
    ScalingActuatorRequest:
      type: object
      properties:
        preset:
          type: string
          description: a named request (operation presets lists them); the other fields are applied over it
        job:
          type: integer
          minimum: 1
          description: a succeeded job whose run (Ubar, mu, Mach, histories, averaging window) fills what the request
            leaves out
        n_L:
          type: number
          exclusiveMinimum: 0
        n_M:
          type: number
          exclusiveMinimum: 0
        n_T:
          type: number
          exclusiveMinimum: 0
        length_ratio:
          type: number
          exclusiveMinimum: 0
        velocity_ratio:
          type: number
          exclusiveMinimum: 0
        density_ratio:
          type: number
          exclusiveMinimum: 0
        ubar:
          type: number
          exclusiveMinimum: 0
        flutter_ubar:
          type: number
          exclusiveMinimum: 0
        margin_above_flutter:
          type: number
          minimum: 0
        peak_ch:
          type: number
          minimum: 0
        peak_flap_rate_deg_per_tbar:
          type: number
          minimum: 0
        peak_power_coefficient:
          type: number
          minimum: 0
        average_power_coefficient:
          type: number
        safety_factor:
          type: number
          exclusiveMinimum: 0
        beta_max_deg:
          type: number
          exclusiveMinimum: 0
        flap_travel_per_sample_deg:
          type: number
          exclusiveMinimum: 0
        sample_period_tau:
          type: number
          exclusiveMinimum: 0
        sample_period_tbar:
          type: number
          exclusiveMinimum: 0
        sample_period_s:
          type: number
          exclusiveMinimum: 0
        actuator_rate_deg_per_tbar:
          type: number
          exclusiveMinimum: 0
        actuator_rate_deg_s:
          type: number
          exclusiveMinimum: 0
        model:
          $ref: "#/components/schemas/ScalingCondition"
        full_scale:
          $ref: "#/components/schemas/ScalingCondition"
        history:
          $ref: "#/components/schemas/ScalingHistory"
      additionalProperties: false
    ScalingAtmosphereRequest:
      type: object
      properties:
        preset:
          type: string
          description: a named request (operation presets lists them); the other fields are applied over it
        temperature_offset_k:
          type: number
      patternProperties:
        ^(geometric_)?altitude_(m|mm|cm|km|in|ft)$:
          oneOf:
            - type: number
            - type: array
              items:
                type: number
              minItems: 1
              maxItems: 1000
      additionalProperties: false
    ScalingPresetsRequest:
      type: object
      properties: {}
      additionalProperties: false
    ScalingPresetsAnswer:
      type: object
      properties:
        operation:
          type: string
        presets:
          type: array
          items:
            type: object
            properties:
              description:
                type: string
              name:
                type: string
              operation:
                type: string
              request:
                type: object
                properties:
                  actuator_rate_deg_s:
                    type: number
                  beta_max_deg:
                    type: number
                  ch:
                    type: number
                  density_ratio:
                    type: number
                  full_scale:
                    type: object
                    properties:
                      chord_ft:
                        type: number
                      density_slug_ft3:
                        type: number
                      mach:
                        type: number
                      speed_of_sound_ft_s:
                        type: number
                  length_ratio:
                    type: number
                  model_values:
                    type: object
                    properties:
                      chord_in:
                        type: number
                      flutter_frequency_hz:
                        type: number
                      pitch_frequency_hz:
                        type: number
                      plunge_frequency_hz:
                        type: number
                      span_in:
                        type: number
                      weight_lb:
                        type: number
                  power_coefficient:
                    type: number
                  sample_period_tau:
                    type: number
                  ubar:
                    type: number
                  velocity_ratio:
                    type: number
      required:
        - operation
        - presets
      description: The answer of POST /v1/scaling/presets
    ScalingLengthInUnits:
      type: object
      properties:
        ft:
          type: number
        in:
          type: number
        m:
          type: number
      required:
        - ft
        - in
        - m
    ScalingDensityInUnits:
      type: object
      properties:
        kg_m3:
          type: number
        slug_ft3:
          type: number
      required:
        - kg_m3
        - slug_ft3
    ScalingVelocityInUnits:
      type: object
      properties:
        ft_s:
          type: number
        kt:
          type: number
        m_s:
          type: number
      required:
        - ft_s
        - kt
        - m_s
    ScalingFullScaleSpeedOfSound:
      type: object
      properties:
        ft_s:
          type: number
        m_s:
          type: number
      required:
        - ft_s
        - m_s
    ScalingViscosityInUnits:
      type: object
      properties:
        pa_s:
          type: number
        slug_per_ft_s:
          type: number
      required:
        - pa_s
        - slug_per_ft_s
    ScalingFlowRatios:
      type: object
      properties:
        density_ratio:
          type: number
        length_ratio:
          type: number
        velocity_ratio:
          type: number
      required:
        - density_ratio
        - length_ratio
        - velocity_ratio
    ScalingFullScaleOverModel:
      type: object
      properties:
        acceleration:
          type: number
        area:
          type: number
        density:
          type: number
        dynamic_viscosity:
          type: number
        energy:
          type: number
        flap_rate:
          type: number
        force:
          type: number
        force_per_span:
          type: number
        frequency:
          type: number
        hinge_moment:
          type: number
        hinge_moment_per_span:
          type: number
        kinematic_viscosity:
          type: number
        length:
          type: number
        mass:
          type: number
        mass_per_span:
          type: number
        moment:
          type: number
        moment_of_inertia:
          type: number
        moment_of_inertia_per_span:
          type: number
        moment_per_span:
          type: number
        power:
          type: number
        power_per_span:
          type: number
        pressure:
          type: number
        static_moment_per_span:
          type: number
        stiffness:
          type: number
        stiffness_per_span:
          type: number
        time:
          type: number
        torsional_stiffness:
          type: number
        torsional_stiffness_per_span:
          type: number
        velocity:
          type: number
      required:
        - acceleration
        - area
        - density
        - dynamic_viscosity
        - energy
        - flap_rate
        - force
        - force_per_span
        - frequency
        - hinge_moment
        - hinge_moment_per_span
        - kinematic_viscosity
        - length
        - mass
        - mass_per_span
        - moment
        - moment_of_inertia
        - moment_of_inertia_per_span
        - moment_per_span
        - power
        - power_per_span
        - pressure
        - static_moment_per_span
        - stiffness
        - stiffness_per_span
        - time
        - torsional_stiffness
        - torsional_stiffness_per_span
        - velocity
    ScalingPrimary:
      type: object
      properties:
        n_L:
          type: number
        n_M:
          type: number
        n_T:
          type: number
      required:
        - n_L
        - n_M
        - n_T
    ScalingRatiosAnswer:
      type: object
      properties:
        conditions:
          type: object
          properties:
            full_scale:
              type: object
              properties:
                chord:
                  $ref: "#/components/schemas/ScalingLengthInUnits"
                density:
                  $ref: "#/components/schemas/ScalingDensityInUnits"
                mach:
                  type: number
                reynolds:
                  type: number
                speed:
                  $ref: "#/components/schemas/ScalingVelocityInUnits"
                speed_of_sound:
                  $ref: "#/components/schemas/ScalingFullScaleSpeedOfSound"
                viscosity:
                  $ref: "#/components/schemas/ScalingViscosityInUnits"
              required:
                - chord
                - density
                - speed
            model:
              type: object
              properties:
                chord:
                  $ref: "#/components/schemas/ScalingLengthInUnits"
                density:
                  $ref: "#/components/schemas/ScalingDensityInUnits"
                mach:
                  type: number
                reynolds:
                  type: number
                speed:
                  $ref: "#/components/schemas/ScalingVelocityInUnits"
                speed_of_sound:
                  $ref: "#/components/schemas/ScalingFullScaleSpeedOfSound"
                viscosity:
                  $ref: "#/components/schemas/ScalingViscosityInUnits"
              required:
                - chord
                - density
                - mach
                - reynolds
                - speed
                - speed_of_sound
                - viscosity
          required:
            - full_scale
            - model
        flow_ratios:
          $ref: "#/components/schemas/ScalingFlowRatios"
        full_scale_over_model:
          $ref: "#/components/schemas/ScalingFullScaleOverModel"
        full_scale_values:
          type: object
          properties:
            chord_in:
              type: number
            flutter_frequency_hz:
              type: number
            pitch_frequency_hz:
              type: number
            plunge_frequency_hz:
              type: number
            span_in:
              type: number
            weight_lb:
              type: number
          required:
            - weight_lb
        model_values:
          type: object
          properties:
            hinge_moment_lbf_ft:
              type: number
            power_hp:
              type: number
          required:
            - hinge_moment_lbf_ft
            - power_hp
        notes:
          type: array
          items:
            type: string
        operation:
          type: string
        paper_comparison:
          type: array
          items:
            type: object
            properties:
              computed:
                type: number
              difference:
                type: number
              name:
                type: string
              note:
                type: string
              paper:
                type: number
            required:
              - computed
              - difference
              - name
              - note
              - paper
        preset:
          type: string
        primary:
          $ref: "#/components/schemas/ScalingPrimary"
        quantities:
          type: array
          items:
            type: object
            properties:
              description:
                type: string
              dimension:
                type: object
                properties:
                  L:
                    type: number
                  M:
                    type: number
                  T:
                    type: number
                required:
                  - L
                  - M
                  - T
              model_over_full_scale:
                type: number
              name:
                type: string
            required:
              - description
              - dimension
              - model_over_full_scale
              - name
        ratios:
          $ref: "#/components/schemas/ScalingFullScaleOverModel"
      required:
        - flow_ratios
        - full_scale_over_model
        - notes
        - operation
        - primary
        - quantities
        - ratios
      description: The answer of POST /v1/scaling/ratios
    ScalingXFlowRatios:
      type: object
      properties:
        density_ratio:
          type: number
        length_ratio:
          type: number
        velocity_ratio:
          type: number
    ScalingAveragePositivePower:
      type: object
      properties:
        hp:
          type: number
        hp_per_ft:
          type: number
        w:
          type: number
        w_per_m:
          type: number
    ScalingConditionsChord:
      type: object
      properties:
        ft:
          type: number
        in:
          type: number
        m:
          type: number
    ScalingConditionsDensity:
      type: object
      properties:
        kg_m3:
          type: number
        slug_ft3:
          type: number
    ScalingFrequencyInUnits:
      type: object
      properties:
        hz:
          type: number
        rad_s:
          type: number
    ScalingConditionsSpeed:
      type: object
      properties:
        ft_s:
          type: number
        kt:
          type: number
        m_s:
          type: number
    ScalingConditionsSpeedOfSound:
      type: object
      properties:
        ft_s:
          type: number
        m_s:
          type: number
    ScalingHingeMoment:
      type: object
      properties:
        lbf_ft:
          type: number
        lbf_ft_per_ft:
          type: number
        n_m:
          type: number
        n_m_per_m:
          type: number
    ScalingFullScaleHistory:
      type: object
      properties:
        hinge_moment_lbf_ft_per_ft:
          type: array
          items:
            type: number
        hinge_moment_n_m_per_m:
          type: array
          items:
            type: number
        power_hp_per_ft:
          type: array
          items:
            type: number
        power_w_per_m:
          type: array
          items:
            type: number
        t_s:
          type: array
          items:
            type: number
        tbar:
          type: array
          items:
            type: number
    ScalingForceInUnits:
      type: object
      properties:
        lbf_ft_per_ft:
          type: number
        n_m_per_m:
          type: number
    ScalingPowerPerSpanInUnits:
      type: object
      properties:
        ft_lbf_s_per_ft:
          type: number
        hp_per_ft:
          type: number
        w_per_m:
          type: number
    ScalingScales:
      type: object
      properties:
        flap_rate_per_deg_per_tbar:
          type: object
          properties:
            deg_s:
              type: number
        hinge_moment_per_unit_ch:
          $ref: "#/components/schemas/ScalingForceInUnits"
        power_per_unit_power_coefficient:
          $ref: "#/components/schemas/ScalingPowerPerSpanInUnits"
        time_per_tbar_s:
          type: number
    ScalingXPrimary:
      type: object
      properties:
        n_L:
          type: number
        n_M:
          type: number
        n_T:
          type: number
    ScalingConvertAnswer:
      type: object
      properties:
        flow_ratios:
          $ref: "#/components/schemas/ScalingXFlowRatios"
        full_scale:
          type: object
          properties:
            average_positive_power:
              $ref: "#/components/schemas/ScalingAveragePositivePower"
            average_power:
              $ref: "#/components/schemas/ScalingAveragePositivePower"
            conditions:
              type: object
              properties:
                chord:
                  $ref: "#/components/schemas/ScalingConditionsChord"
                density:
                  $ref: "#/components/schemas/ScalingConditionsDensity"
                mach:
                  type: number
                pitch_frequency:
                  $ref: "#/components/schemas/ScalingFrequencyInUnits"
                span:
                  $ref: "#/components/schemas/ScalingConditionsChord"
                speed:
                  $ref: "#/components/schemas/ScalingConditionsSpeed"
                speed_of_sound:
                  $ref: "#/components/schemas/ScalingConditionsSpeedOfSound"
                time_per_tbar_s:
                  type: number
                ubar:
                  type: number
            hinge_moment:
              $ref: "#/components/schemas/ScalingHingeMoment"
            history:
              $ref: "#/components/schemas/ScalingFullScaleHistory"
            power:
              $ref: "#/components/schemas/ScalingAveragePositivePower"
            scales:
              $ref: "#/components/schemas/ScalingScales"
        input:
          type: object
          properties:
            average_interval_tbar:
              type: array
              items:
                type: number
            average_positive_power_coefficient:
              type: number
            average_power_coefficient:
              type:
                - "null"
                - number
            ch:
              type: number
            power_coefficient:
              type: number
        model:
          type: object
          properties:
            average_positive_power:
              $ref: "#/components/schemas/ScalingAveragePositivePower"
            average_power:
              $ref: "#/components/schemas/ScalingAveragePositivePower"
            conditions:
              type: object
              properties:
                chord:
                  $ref: "#/components/schemas/ScalingConditionsChord"
                density:
                  $ref: "#/components/schemas/ScalingConditionsDensity"
                pitch_frequency:
                  $ref: "#/components/schemas/ScalingFrequencyInUnits"
                span:
                  $ref: "#/components/schemas/ScalingConditionsChord"
                speed:
                  $ref: "#/components/schemas/ScalingConditionsSpeed"
                time_per_tbar_s:
                  type: number
                ubar:
                  type: number
            hinge_moment:
              $ref: "#/components/schemas/ScalingHingeMoment"
            history:
              $ref: "#/components/schemas/ScalingFullScaleHistory"
            power:
              $ref: "#/components/schemas/ScalingAveragePositivePower"
            scales:
              $ref: "#/components/schemas/ScalingScales"
        nondimensional:
          type: object
          properties:
            average_power_bar:
              type: number
            hinge_moment_bar:
              type: number
            hinge_moment_bar_per_unit_ch:
              type: number
            mass_ratio:
              type: number
            note:
              type: string
            power_bar:
              type: number
            power_bar_per_unit_power_coefficient:
              type: number
        notes:
          type: array
          items:
            type: string
        operation:
          type: string
        primary:
          $ref: "#/components/schemas/ScalingXPrimary"
        ratios:
          type: object
          properties:
            frequency:
              type: number
            hinge_moment:
              type: number
            hinge_moment_per_span:
              type: number
            power:
              type: number
            power_per_span:
              type: number
            time:
              type: number
        ubar:
          type: number
      required:
        - full_scale
        - input
        - notes
        - operation
        - ubar
      description: The answer of POST /v1/scaling/convert
    ScalingFullScaleAvailableRate:
      type: object
      properties:
        deg_s:
          type: number
        rad_s:
          type: number
      required:
        - deg_s
        - rad_s
    ScalingFullScaleAveragePower:
      type: object
      properties:
        hp_per_ft:
          type: number
        w_per_m:
          type: number
      required:
        - hp_per_ft
        - w_per_m
    ScalingConditionsPitchFrequency:
      type: object
      properties:
        hz:
          type: number
        rad_s:
          type: number
      required:
        - hz
        - rad_s
    ScalingFullScaleHingeMoment:
      type: object
      properties:
        lbf_ft_per_ft:
          type: number
        n_m_per_m:
          type: number
      required:
        - lbf_ft_per_ft
        - n_m_per_m
    ScalingScalesPowerPerUnitPowerCoefficient:
      type: object
      properties:
        ft_lbf_s_per_ft:
          type: number
        hp_per_ft:
          type: number
        w_per_m:
          type: number
      required:
        - ft_lbf_s_per_ft
        - hp_per_ft
        - w_per_m
    ScalingFullScaleScales:
      type: object
      properties:
        flap_rate_per_deg_per_tbar:
          type: object
          properties:
            deg_s:
              type: number
          required:
            - deg_s
        hinge_moment_per_unit_ch:
          $ref: "#/components/schemas/ScalingFullScaleHingeMoment"
        power_per_unit_power_coefficient:
          $ref: "#/components/schemas/ScalingScalesPowerPerUnitPowerCoefficient"
        time_per_tbar_s:
          type: number
      required:
        - flap_rate_per_deg_per_tbar
        - hinge_moment_per_unit_ch
        - power_per_unit_power_coefficient
        - time_per_tbar_s
    ScalingActuatorAnswer:
      type: object
      properties:
        demand:
          type: object
          properties:
            average_power_coefficient:
              type:
                - "null"
                - number
            peak_ch:
              type:
                - "null"
                - number
            peak_flap_rate_deg_per_tbar:
              type:
                - "null"
                - number
            peak_power_coefficient:
              type:
                - "null"
                - number
            peak_power_is_bound:
              type: boolean
            safety_factor:
              type: number
          required:
            - average_power_coefficient
            - peak_ch
            - peak_flap_rate_deg_per_tbar
            - peak_power_coefficient
            - peak_power_is_bound
            - safety_factor
        design_ubar:
          type: number
        design_ubar_source:
          type: string
        flow_ratios:
          $ref: "#/components/schemas/ScalingFlowRatios"
        full_scale:
          type: object
          properties:
            available_rate:
              $ref: "#/components/schemas/ScalingFullScaleAvailableRate"
            average_power:
              $ref: "#/components/schemas/ScalingFullScaleAveragePower"
            conditions:
              type: object
              properties:
                chord:
                  $ref: "#/components/schemas/ScalingLengthInUnits"
                density:
                  $ref: "#/components/schemas/ScalingDensityInUnits"
                mach:
                  type: number
                pitch_frequency:
                  $ref: "#/components/schemas/ScalingConditionsPitchFrequency"
                speed:
                  $ref: "#/components/schemas/ScalingVelocityInUnits"
                speed_of_sound:
                  $ref: "#/components/schemas/ScalingFullScaleSpeedOfSound"
                time_per_tbar_s:
                  type: number
                ubar:
                  type: number
              required:
                - chord
                - density
                - mach
                - pitch_frequency
                - speed
                - speed_of_sound
                - time_per_tbar_s
                - ubar
            flap_rate:
              $ref: "#/components/schemas/ScalingFullScaleAvailableRate"
            hinge_moment:
              $ref: "#/components/schemas/ScalingFullScaleHingeMoment"
            power:
              $ref: "#/components/schemas/ScalingFullScaleAveragePower"
            required_tracking_rate:
              $ref: "#/components/schemas/ScalingFullScaleAvailableRate"
            sample_period_s:
              type: number
            scales:
              $ref: "#/components/schemas/ScalingFullScaleScales"
          required:
            - available_rate
            - conditions
            - required_tracking_rate
            - sample_period_s
            - scales
        model:
          type: object
          properties:
            available_rate:
              $ref: "#/components/schemas/ScalingFullScaleAvailableRate"
            average_power:
              $ref: "#/components/schemas/ScalingFullScaleAveragePower"
            conditions:
              type: object
              properties:
                chord:
                  $ref: "#/components/schemas/ScalingLengthInUnits"
                density:
                  $ref: "#/components/schemas/ScalingDensityInUnits"
                pitch_frequency:
                  $ref: "#/components/schemas/ScalingConditionsPitchFrequency"
                speed:
                  $ref: "#/components/schemas/ScalingVelocityInUnits"
                time_per_tbar_s:
                  type: number
                ubar:
                  type: number
              required:
                - chord
                - density
                - pitch_frequency
                - speed
                - time_per_tbar_s
                - ubar
            flap_rate:
              $ref: "#/components/schemas/ScalingFullScaleAvailableRate"
            hinge_moment:
              $ref: "#/components/schemas/ScalingFullScaleHingeMoment"
            power:
              $ref: "#/components/schemas/ScalingFullScaleAveragePower"
            required_tracking_rate:
              $ref: "#/components/schemas/ScalingFullScaleAvailableRate"
            sample_period_s:
              type: number
            scales:
              $ref: "#/components/schemas/ScalingFullScaleScales"
          required:
            - available_rate
            - average_power
            - conditions
            - flap_rate
            - hinge_moment
            - power
            - required_tracking_rate
            - sample_period_s
            - scales
        notes:
          type: array
          items:
            type: string
        operation:
          type: string
        primary:
          $ref: "#/components/schemas/ScalingPrimary"
        tracking:
          type: object
          properties:
            available_rate_deg_per_tbar:
              type: number
            fraction_of_travel:
              type: number
            note:
              type: string
            required_rate_deg_per_tbar:
              type: number
            sample_period_tau:
              type: number
            sample_period_tbar:
              type: number
            tracks_within_one_sample:
              type: boolean
            travel_available_per_sample_deg:
              type: number
            travel_per_sample_deg:
              type: number
          required:
            - available_rate_deg_per_tbar
            - fraction_of_travel
            - note
            - required_rate_deg_per_tbar
            - sample_period_tau
            - sample_period_tbar
            - tracks_within_one_sample
            - travel_available_per_sample_deg
            - travel_per_sample_deg
      required:
        - demand
        - design_ubar
        - design_ubar_source
        - full_scale
        - notes
        - operation
        - tracking
      description: The answer of POST /v1/scaling/actuator
    ScalingPointsGeometricAltitude:
      type: object
      properties:
        ft:
          type: number
        m:
          type: number
      required:
        - ft
        - m
    ScalingAtmosphereAnswer:
      type: object
      properties:
        model:
          type: string
        operation:
          type: string
        points:
          type: array
          items:
            type: object
            properties:
              density:
                $ref: "#/components/schemas/ScalingDensityInUnits"
              geometric_altitude:
                $ref: "#/components/schemas/ScalingPointsGeometricAltitude"
              geopotential_altitude:
                $ref: "#/components/schemas/ScalingPointsGeometricAltitude"
              kinematic_viscosity:
                type: object
                properties:
                  ft2_s:
                    type: number
                  m2_s:
                    type: number
                required:
                  - ft2_s
                  - m2_s
              pressure:
                type: object
                properties:
                  pa:
                    type: number
                  psf:
                    type: number
                required:
                  - pa
                  - psf
              speed_of_sound:
                $ref: "#/components/schemas/ScalingVelocityInUnits"
              temperature_k:
                type: number
              viscosity:
                $ref: "#/components/schemas/ScalingViscosityInUnits"
            required:
              - density
              - geometric_altitude
              - geopotential_altitude
              - kinematic_viscosity
              - pressure
              - speed_of_sound
              - temperature_k
              - viscosity
        temperature_offset_k:
          type: number
      required:
        - model
        - operation
        - points
        - temperature_offset_k
      description: The answer of POST /v1/scaling/atmosphere
    ScalingGroupsAnswer:
      type: object
      properties:
        conditions:
          type: object
          properties:
            chord:
              $ref: "#/components/schemas/ScalingConditionsChord"
            density:
              $ref: "#/components/schemas/ScalingConditionsDensity"
            mach:
              type: number
            reynolds:
              type: number
            speed:
              $ref: "#/components/schemas/ScalingConditionsSpeed"
            speed_of_sound:
              $ref: "#/components/schemas/ScalingConditionsSpeedOfSound"
            ubar:
              type: number
            viscosity:
              type: object
              properties:
                pa_s:
                  type: number
                slug_per_ft_s:
                  type: number
        groups:
          type: array
          items:
            type: object
            properties:
              definition:
                type: string
              kind:
                type: string
              missing:
                type: string
              name:
                type: string
              symbol:
                type: string
              value:
                type:
                  - "null"
                  - number
        not_computed:
          type: array
          items:
            type: string
        notes:
          type: array
          items:
            type: string
        operation:
          type: string
        values:
          type: object
          properties:
            a_h:
              type: number
            c_beta:
              type: number
            flap_amplitude_deg:
              type: "null"
            flap_phase_deg:
              type: "null"
            gamma:
              type: number
            mach:
              type: number
            mass_ratio:
              type: number
            omega_alpha_over_omega:
              type: "null"
            omega_beta_over_omega_alpha:
              type: number
            omega_h_over_omega_alpha:
              type: number
            pitch_amplitude_deg:
              type: "null"
            pitch_phase_deg:
              type: "null"
            plunge_amplitude:
              type: "null"
            r_alpha_squared:
              type: number
            r_beta_squared:
              type: number
            reduced_frequency:
              type: "null"
            reynolds:
              type: number
            ubar:
              type: number
            x_alpha:
              type: number
            x_beta:
              type: number
      required:
        - conditions
        - groups
        - not_computed
        - notes
        - operation
        - values
      description: The answer of POST /v1/scaling/groups
    ScalingSimilarityAnswer:
      type: object
      properties:
        flow_ratios:
          $ref: "#/components/schemas/ScalingXFlowRatios"
        groups:
          type: array
          items:
            type: object
            properties:
              compared:
                type: boolean
              consequence:
                type: string
              difference:
                type:
                  - "null"
                  - number
              full_scale:
                type:
                  - "null"
                  - number
              kind:
                type: string
              matched:
                type: boolean
              missing:
                type: object
                properties:
                  full_scale:
                    type: string
                  model:
                    type: string
              model:
                type:
                  - "null"
                  - number
              name:
                type: string
              relative_difference:
                type:
                  - "null"
                  - number
              symbol:
                type: string
        mach_reynolds:
          type: object
          properties:
            kept:
              type: string
            mach_full_scale:
              type: number
            mach_model:
              type: number
            message:
              type: string
            model_density_factor_for_reynolds:
              type: number
            reynolds_full_scale:
              type: number
            reynolds_model:
              type: number
            reynolds_ratio:
              type: number
        mismatches:
          type: array
          items:
            type: object
            properties:
              consequence:
                type: string
              difference:
                type: number
              full_scale:
                type: number
              model:
                type: number
              name:
                type: string
              relative_difference:
                type: number
              symbol:
                type: string
        not_compared:
          type: array
          items:
            type: string
        operation:
          type: string
        primary:
          $ref: "#/components/schemas/ScalingXPrimary"
        similar:
          type: boolean
        summary:
          type: string
        tolerances:
          type: object
          properties:
            angle_tolerance_deg:
              type: number
            location_tolerance:
              type: number
            relative_tolerance:
              type: number
      required:
        - flow_ratios
        - groups
        - mach_reynolds
        - mismatches
        - not_compared
        - operation
        - primary
        - similar
        - summary
        - tolerances
      description: The answer of POST /v1/scaling/similarity
